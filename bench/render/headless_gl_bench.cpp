// The same OpenGL frame drawn by Mesa through OSMesa (no X server at all) and through GLX
// on the X display (Xvfb with llvmpipe under cmake/run-with-display.sh): prints each path's
// GL_RENDERER and its time per frame, and their ratio. It shows what "headless" costs here;
// Debian's VTK 9.1 itself can only take the GLX path (docs/architecture.md, "Headless").
//   cmake/run-with-display.sh build/release/bench/render/bench_headless_gl [frames]
#include <GL/gl.h>
#include <GL/glx.h>
#include <GL/osmesa.h>
#include <X11/Xlib.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 1280;   // px
constexpr int kHeight = 720;   // px
constexpr int kSpheres = 200;  // lit spheres of 32 x 16 quads, as in a busy scene

// one frame: clear, light, draw the spheres (immediate mode), wait, read the pixels back
void drawFrame(int frame, std::vector<unsigned char>& pixels) {
  glViewport(0, 0, kWidth, kHeight);
  glClearColor(0.9f, 0.9f, 0.95f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.16, 0.16, -0.09, 0.09, 0.2, 50.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0, 0, -12);
  glRotated(frame * 2.0, 0, 1, 0);
  for (int s = 0; s < kSpheres; ++s) {
    glPushMatrix();
    glTranslated((s % 20) - 9.5, (s / 20) - 4.5, std::sin(s * 0.7));
    glColor3d(0.3 + 0.7 * (s % 3) / 2.0, 0.5, 0.8);
    for (int i = 0; i < 16; ++i) {
      const double a0 = M_PI * i / 16 - M_PI / 2, a1 = M_PI * (i + 1) / 16 - M_PI / 2;
      glBegin(GL_QUAD_STRIP);
      for (int j = 0; j <= 32; ++j) {
        const double b = 2 * M_PI * j / 32;
        for (double a : {a0, a1}) {
          const double x = 0.4 * std::cos(a) * std::cos(b), y = 0.4 * std::sin(a),
                       z = 0.4 * std::cos(a) * std::sin(b);
          glNormal3d(x, y, z);
          glVertex3d(x, y, z);
        }
      }
      glEnd();
    }
    glPopMatrix();
  }
  glFinish();
  glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
}

// pixels that are not the background: the frame was drawn into this context
int drawnPixels(const std::vector<unsigned char>& pixels) {
  int drawn = 0;
  for (size_t i = 0; i + 3 < pixels.size(); i += 4) drawn += pixels[i] < 200;
  return drawn;
}

// ms per frame over `frames` frames, after two warm-up frames
double timeFrames(int frames, std::vector<unsigned char>& pixels) {
  drawFrame(0, pixels);
  drawFrame(1, pixels);
  std::printf("  %d of %d pixels drawn\n", drawnPixels(pixels), kWidth * kHeight);
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < frames; ++k) drawFrame(k, pixels);
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
             .count() /
         frames;
}

double runOsMesa(int frames, std::vector<unsigned char>& pixels) {
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<unsigned char> buffer(4 * kWidth * kHeight);
  if (context == nullptr ||
      !OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, kWidth, kHeight)) {
    std::fprintf(stderr, "bench_headless_gl: OSMesa context failed\n");
    return -1;
  }
  std::printf("OSMesa (no X):   GL_RENDERER %s\n", glGetString(GL_RENDERER));
  const double ms = timeFrames(frames, pixels);
  OSMesaDestroyContext(context);
  return ms;
}

double runGlx(int frames, std::vector<unsigned char>& pixels) {
  Display* display = XOpenDisplay(nullptr);
  if (display == nullptr) {
    std::fprintf(stderr, "bench_headless_gl: no X display (run under cmake/run-with-display.sh)\n");
    return -1;
  }
  int attributes[] = {GLX_RGBA, GLX_DEPTH_SIZE, 24, GLX_DOUBLEBUFFER, None};
  XVisualInfo* visual = glXChooseVisual(display, DefaultScreen(display), attributes);
  if (visual == nullptr) {
    std::fprintf(stderr, "bench_headless_gl: no GLX visual\n");
    return -1;
  }
  XSetWindowAttributes wa{};
  wa.colormap =
      XCreateColormap(display, RootWindow(display, visual->screen), visual->visual, AllocNone);
  const Window window =
      XCreateWindow(display, RootWindow(display, visual->screen), 0, 0, kWidth, kHeight, 0,
                    visual->depth, InputOutput, visual->visual, CWColormap, &wa);
  XMapWindow(display, window);
  GLXContext context = glXCreateContext(display, visual, nullptr, True);
  glXMakeCurrent(display, window, context);
  std::printf("GLX on %s: GL_RENDERER %s\n", DisplayString(display), glGetString(GL_RENDERER));
  const double ms = timeFrames(frames, pixels);
  glXMakeCurrent(display, None, nullptr);
  glXDestroyContext(display, context);
  XDestroyWindow(display, window);
  XCloseDisplay(display);
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  std::vector<unsigned char> pixels(4 * kWidth * kHeight);
  std::printf("%d frames of %d lit spheres (%d triangles), %dx%d, glFinish + glReadPixels\n",
              frames, kSpheres, kSpheres * 16 * 32 * 2, kWidth, kHeight);
  const double osmesa = runOsMesa(frames, pixels);
  std::fill(pixels.begin(), pixels.end(), 255);
  const double glx = runGlx(frames, pixels);
  if (osmesa > 0) std::printf("OSMesa: %.1f ms per frame\n", osmesa);
  if (glx > 0) std::printf("GLX:    %.1f ms per frame\n", glx);
  if (osmesa > 0 && glx > 0) std::printf("GLX / OSMesa: %.2f\n", glx / osmesa);
  return osmesa > 0 && glx > 0 ? 0 : 1;
}
