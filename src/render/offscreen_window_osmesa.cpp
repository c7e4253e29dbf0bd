/// @file offscreen_window_osmesa.cpp
/// @brief OffscreenWindow on Mesa's OSMesa, for VTK builds without native offscreen support.
///
/// Debian 12 builds VTK 9.1 for X only (no VTK_OPENGL_HAS_OSMESA), so vtkOSOpenGLRenderWindow
/// is missing. Instead, loci makes an OSMesa context current itself (core profile 3.2, 24-bit
/// depth) and lets a vtkGenericOpenGLRenderWindow draw into whatever context is current. Two
/// things stand between GLEW, which VTK uses to load OpenGL entry points, and that context:
///
/// 1. Debian's GLEW is built for GLX and looks entry points up with glXGetProcAddressARB (or
///    glXGetProcAddress). The executable defines both, returning OSMesaGetProcAddress, and
///    links libOSMesa ahead of VTK's GL libraries so that GL 1.1 symbols bind to it.
/// 2. glewInit() loads every GL entry point, then fails with GLEW_ERROR_NO_GLX_DISPLAY (4)
///    when it looks for a GLX display for its GLX extensions — which an OSMesa context never
///    has. VTK 9.1 treats any non-zero result as fatal ("GLEW could not be initialized:
///    Unknown error") and leaves the window uninitialised. The executable therefore also
///    defines glewInit, calling GLEW's own and reporting that one result as success.
/// The executable exports these symbols (-Wl,--export-dynamic-symbol, see src/CMakeLists.txt)
/// so that they take precedence over the libraries' definitions.
///
/// VTK's module autoinit (vtk_module_autoinit in CMake) must be on for the targets that
/// render, or the object factories are missing and the image comes out black.
#include <GL/osmesa.h>
#include <dlfcn.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkWindowToImageFilter.h>

#include <stdexcept>
#include <vector>

#include "render/offscreen_window.hpp"

extern "C" {

// (1) GLEW's lookups of GL entry points, answered by OSMesa.
void* glXGetProcAddressARB(const unsigned char* name) {
  return reinterpret_cast<void*>(OSMesaGetProcAddress(reinterpret_cast<const char*>(name)));
}
void* glXGetProcAddress(const unsigned char* name) {
  return glXGetProcAddressARB(name);
}

// (2) glewInit with GLEW_ERROR_NO_GLX_DISPLAY (4) taken for GLEW_OK (0): the GL part, all
// that VTK uses, loaded; only the GLX part, meaningless here, did not.
unsigned int glewInit(void) {
  using GlewInit = unsigned int (*)(void);
  static const auto real = reinterpret_cast<GlewInit>(dlsym(RTLD_NEXT, "glewInit"));
  if (real == nullptr) return 1;  // GLEW_ERROR_NO_GL_VERSION: VTK reports it
  const unsigned int result = real();
  constexpr unsigned int kGlewOk = 0, kGlewErrorNoGlxDisplay = 4;
  return result == kGlewErrorNoGlxDisplay ? kGlewOk : result;
}

}  // extern "C"

namespace loci {

struct OffscreenWindow::Backend {
  OSMesaContext context = nullptr;
  // OSMesa's default framebuffer (RGBA). VTK draws into framebuffer objects of its own and reads
  // the image back from them, so this one is never drawn into and stays at a token size: sized
  // to each figure, it cost 60 MB of resident memory and its pages' faults (BENCHMARKS.md).
  static constexpr int kDefaultFramebufferSize = 16;
  std::vector<unsigned char> buffer =
      std::vector<unsigned char>(4 * kDefaultFramebufferSize * kDefaultFramebufferSize);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
};

OffscreenWindow::OffscreenWindow() : backend_(std::make_unique<Backend>()) {
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            2,
                            0};
  backend_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (backend_->context == nullptr)
    throw std::runtime_error("OSMesa: cannot create an OpenGL 3.2 core context");
  if (!OSMesaMakeCurrent(backend_->context, backend_->buffer.data(), GL_UNSIGNED_BYTE,
                         Backend::kDefaultFramebufferSize, Backend::kDefaultFramebufferSize))
    throw std::runtime_error("OSMesa: cannot make the offscreen context current");

  vtkGenericOpenGLRenderWindow* w = backend_->window;
  // The context is current whenever VTK asks: it is the only one in this process.
  w->SetReadyForRendering(true);
  w->SetIsDirect(true);
  w->SetSupportsOpenGL(true);
  w->SetIsCurrent(true);
  w->SetOffScreenRendering(true);
  // 4× multisampling for smooth lines and edges. llvmpipe offers no more (asking for 8 gives
  // byte-identical images); it is half the cost of a figure (BENCHMARKS.md).
  w->SetMultiSamples(4);
  // Nothing is ever shown, so no frame is swapped: when it swaps, VTK copies each finished
  // frame into its display framebuffers, resolving the four samples a pixel, and loci reads the
  // image from the render framebuffer anyway. The copy was 50 ms a 1000 × 2200 frame, 0.4 s of
  // the 12-figure batch; the images are byte-identical without it (BENCHMARKS.md).
  w->SetSwapBuffers(false);
}

OffscreenWindow::~OffscreenWindow() {
  backend_->window->Finalize();
  OSMesaDestroyContext(backend_->context);
}

vtkRenderWindow* OffscreenWindow::window() {
  return backend_->window;
}

void OffscreenWindow::resize(int width, int height) {
  backend_->window->SetSize(width, height);
}

vtkSmartPointer<vtkImageData> OffscreenWindow::render() {
  backend_->window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(backend_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();  // the render framebuffer: with no swaps the front one stays blank
  grab->ShouldRerenderOff();
  grab->Update();
  vtkSmartPointer<vtkImageData> image = grab->GetOutput();
  return image;
}

void OffscreenWindow::clear() {
  vtkRendererCollection* renderers = backend_->window->GetRenderers();
  while (renderers->GetNumberOfItems() > 0)
    backend_->window->RemoveRenderer(renderers->GetFirstRenderer());
}

}  // namespace loci
