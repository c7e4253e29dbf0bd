/// @file draining_mapper.cpp
#include "render/draining_mapper.hpp"

#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace loci {

vtkStandardNewMacro(DrainingPolyDataMapper);

void DrainingPolyDataMapper::RenderPiece(vtkRenderer* renderer, vtkActor* actor) {
  Superclass::RenderPiece(renderer, actor);
  renderer->GetRenderWindow()->WaitForCompletion();
}

}  // namespace loci
