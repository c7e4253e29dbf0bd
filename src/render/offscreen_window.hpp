/// @file offscreen_window.hpp
/// @brief A VTK render window drawn offscreen, with no display: the one interface behind
/// which the OpenGL context lives (OSMesa today; EGL could slot in behind it).
#pragma once

#include <vtkSmartPointer.h>
#include <memory>

class vtkImageData;
class vtkRenderWindow;

namespace loci {

/// Owns an offscreen OpenGL context and a VTK render window drawing into it. Create one per
/// process and reuse it across figures: the context and its compiled shaders are kept.
class OffscreenWindow {
 public:
  OffscreenWindow();
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  /// The window to add renderers to; its renderers are removed by clear().
  vtkRenderWindow* window();

  /// Sets the image size in pixels.
  void resize(int width, int height);

  /// Renders once and returns the image (RGB, 8 bits per channel).
  vtkSmartPointer<vtkImageData> render();

  /// Removes every renderer, ready for the next figure.
  void clear();

 private:
  struct Backend;
  std::unique_ptr<Backend> backend_;
};

}  // namespace loci
