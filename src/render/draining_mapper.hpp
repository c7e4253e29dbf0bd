/// @file draining_mapper.hpp
/// @brief A poly-data mapper that waits, once it has drawn, until llvmpipe has rasterised what
/// it drew.
#pragma once

#include <vtkOpenGLPolyDataMapper.h>

namespace loci {

/// Without the wait (WaitForCompletion, a glFinish), the triangles of all of a panel's surfaces
/// are binned ahead of the rasteriser threads and llvmpipe holds them all at once: a figure of
/// three 361 × 361 surfaces peaked a quarter higher (BENCHMARKS.md).
class DrainingPolyDataMapper : public vtkOpenGLPolyDataMapper {
 public:
  static DrainingPolyDataMapper* New();
  vtkTypeMacro(DrainingPolyDataMapper, vtkOpenGLPolyDataMapper)
  void RenderPiece(vtkRenderer* renderer, vtkActor* actor) override;

 protected:  // reference-counted, as every VTK object: made by New() only
  DrainingPolyDataMapper() = default;
  ~DrainingPolyDataMapper() override = default;
};

}  // namespace loci
