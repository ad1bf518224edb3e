// The only translation unit that talks to OpenGL.
#define GL_GLEXT_PROTOTYPES 1
#include "render/osmesa_renderer.hpp"

// clang-format off
#include <GL/osmesa.h>  // before glext.h, which needs its types
#include <GL/glext.h>
// clang-format on

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace stylet {
namespace {

// Lighting per vertex (a headlight at the camera and a room light, both two-sided), so that the fragment
// shaders are as cheap as llvmpipe's fill rate needs: plain surfaces only pass their colour on.
const char* const kVertexShader = R"(#version 450 core
layout(location = 0) in vec3 position_mm;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;
layout(location = 3) in vec3 pattern;
layout(location = 4) in vec4 second_colour;
uniform mat4 clip_from_world;
uniform mat3 camera_from_world;
uniform float ambient;
uniform vec3 room_light;
out vec4 lit_colour;
out vec4 lit_second_colour;
out vec2 checker;
out vec4 base_colour;
out vec3 ribbon;
void main() {
  gl_Position = clip_from_world * vec4(position_mm, 1.0);
  vec3 n = normalize(camera_from_world * normal);
  float light = ambient + (1.0 - ambient) * max(abs(n.z), abs(dot(n, room_light)));
  lit_colour = vec4(colour.rgb * light, colour.a);
  lit_second_colour = vec4(second_colour.rgb * light, second_colour.a);
  checker = pattern.xy;
  base_colour = colour;
  ribbon = pattern;
}
)";

const char* const kPlainFragmentShader = R"(#version 450 core
in vec4 lit_colour;
out vec4 fragment;
void main() { fragment = lit_colour; }
)";

// The checkerboard is box-filtered over the pixel's footprint so that its edges are anti-aliased like
// geometry edges (multisampling shades once per pixel).
// A ribbon's coverage from its distance to the axis and past the far end in pixels (fwidth turns mm into
// pixels), shaded as a cylinder under the headlight.
const char* const kRibbonFragmentShader = R"(#version 450 core
in vec4 base_colour;
in vec3 ribbon;
uniform float ambient;
out vec4 fragment;
void main() {
  float radius = ribbon.z;
  float across = clamp((radius - abs(ribbon.x)) / max(fwidth(ribbon.x), 1e-6) + 0.5, 0.0, 1.0);
  float along = clamp(-ribbon.y / max(fwidth(ribbon.y), 1e-6) + 0.5, 0.0, 1.0);
  float facing = sqrt(max(0.0, 1.0 - (ribbon.x / radius) * (ribbon.x / radius)));
  float light = ambient + (1.0 - ambient) * facing;
  fragment = vec4(base_colour.rgb * light, base_colour.a * across * along);
}
)";

const char* const kCheckerFragmentShader = R"(#version 450 core
in vec4 lit_colour;
in vec4 lit_second_colour;
in vec2 checker;
out vec4 fragment;
float filteredSquareWave(float p, float w) {
  return 2.0 * (abs(fract((p - 0.5 * w) * 0.5) - 0.5) - abs(fract((p + 0.5 * w) * 0.5) - 0.5)) / w;
}
void main() {
  vec2 w = fwidth(checker) + vec2(1e-5);
  float t = 0.5 - 0.5 * filteredSquareWave(checker.x, w.x) * filteredSquareWave(checker.y, w.y);
  fragment = mix(lit_colour, lit_second_colour, clamp(t, 0.0, 1.0));
}
)";

GLuint compileShader(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("renderer: shader does not compile: ") + log);
  }
  return shader;
}

struct ShaderProgram {
  GLuint id = 0;
  GLint clip = -1, rotation = -1, ambient = -1, light = -1;
};

// A bilinear tap of the wide pinhole canvas for one pixel of the distorted frame.
struct RemapTap {
  std::int32_t offset = -1;       ///< byte offset of the top-left source pixel; -1: outside the canvas
  std::uint16_t weights[4] = {};  ///< of the top-left, top-right, bottom-left, bottom-right pixel; sum 256
};

}  // namespace

struct OsMesaRenderer::Gl {
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> context_buffer = std::vector<std::uint8_t>(16 * 16 * 4);
  GLuint vertex_array = 0, vertex_buffer = 0;
  ShaderProgram plain, checker, ribbon;
  GLuint multisample_framebuffer = 0, multisample_colour = 0, multisample_depth = 0;
  GLuint resolve_framebuffer = 0, resolve_colour = 0;
  std::size_t buffer_capacity_bytes = 0;
  Camera pinhole;  ///< what OpenGL draws: the camera without distortion, on a canvas wide enough
  std::vector<std::uint8_t> canvas_rgba;
  std::vector<RemapTap> remap;  ///< empty for an undistorted camera
  SceneMesh mesh;

  ~Gl() {
    if (!context) return;
    OSMesaMakeCurrent(context, context_buffer.data(), GL_UNSIGNED_BYTE, 16, 16);
    glDeleteBuffers(1, &vertex_buffer);
    glDeleteVertexArrays(1, &vertex_array);
    glDeleteProgram(plain.id);
    glDeleteProgram(checker.id);
    glDeleteProgram(ribbon.id);
    glDeleteFramebuffers(1, &multisample_framebuffer);
    glDeleteFramebuffers(1, &resolve_framebuffer);
    glDeleteRenderbuffers(1, &multisample_colour);
    glDeleteRenderbuffers(1, &multisample_depth);
    glDeleteRenderbuffers(1, &resolve_colour);
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbinds, so that the context's framebuffer is freed too
    OSMesaDestroyContext(context);
  }
  void makeCurrent() {
    if (!OSMesaMakeCurrent(context, context_buffer.data(), GL_UNSIGNED_BYTE, 16, 16))
      throw std::runtime_error("renderer: OSMesaMakeCurrent failed");
  }
};

namespace {

ShaderProgram linkProgram(const char* vertex_source, const char* fragment_source) {
  const GLuint vs = compileShader(GL_VERTEX_SHADER, vertex_source);
  const GLuint fs = compileShader(GL_FRAGMENT_SHADER, fragment_source);
  ShaderProgram program;
  program.id = glCreateProgram();
  glAttachShader(program.id, vs);
  glAttachShader(program.id, fs);
  glLinkProgram(program.id);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint linked = 0;
  glGetProgramiv(program.id, GL_LINK_STATUS, &linked);
  if (!linked) throw std::runtime_error("renderer: shader program does not link");
  program.clip = glGetUniformLocation(program.id, "clip_from_world");
  program.rotation = glGetUniformLocation(program.id, "camera_from_world");
  program.ambient = glGetUniformLocation(program.id, "ambient");
  program.light = glGetUniformLocation(program.id, "room_light");
  return program;
}

// The pinhole canvas that covers every pixel of the distorted frame, and the map from frame to canvas.
void planDistortion(const Camera& camera, Camera& pinhole, std::vector<RemapTap>& remap) {
  pinhole = camera;
  pinhole.intrinsics.distortion = {0, 0, 0, 0, 0};
  const CameraIntrinsics& k = camera.intrinsics;
  if (!k.distorted()) return;
  const int w = k.width_px, h = k.height_px;
  std::vector<Eigen::Vector2d> source(static_cast<std::size_t>(w) * h);
  double min_x = 1e300, min_y = 1e300, max_x = -1e300, max_y = -1e300;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const Eigen::Vector2d distorted((u - k.cx_px) / k.fx_px, (v - k.cy_px) / k.fy_px);
      const Eigen::Vector2d ideal = camera.undistortNormalized(distorted);
      if (!((camera.distortNormalized(ideal) - distorted).norm() < 1e-6))
        throw std::runtime_error("renderer: camera " + camera.name +
                                 ": the distortion cannot be inverted over the whole frame (it folds); use "
                                 "smaller distortion coefficients");
      const Eigen::Vector2d s(k.fx_px * ideal.x() + k.cx_px, k.fy_px * ideal.y() + k.cy_px);
      source[static_cast<std::size_t>(v) * w + u] = s;
      min_x = std::min(min_x, s.x()), max_x = std::max(max_x, s.x());
      min_y = std::min(min_y, s.y()), max_y = std::max(max_y, s.y());
    }
  }
  if (!std::isfinite(min_x + max_x + min_y + max_y) || max_x - min_x > 4.0 * w || max_y - min_y > 4.0 * h)
    throw std::runtime_error(
        "renderer: the camera's distortion folds the image (it is not invertible over "
        "the frame); use smaller distortion coefficients");
  const int x0 = static_cast<int>(std::floor(min_x)) - 2, y0 = static_cast<int>(std::floor(min_y)) - 2;
  pinhole.intrinsics.width_px = static_cast<int>(std::ceil(max_x)) + 3 - x0;
  pinhole.intrinsics.height_px = static_cast<int>(std::ceil(max_y)) + 3 - y0;
  pinhole.intrinsics.cx_px = k.cx_px - x0;
  pinhole.intrinsics.cy_px = k.cy_px - y0;
  remap.resize(source.size());
  const int cw = pinhole.intrinsics.width_px, ch = pinhole.intrinsics.height_px;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const double sx = source[i].x() - x0, sy = source[i].y() - y0;
    const int ix = static_cast<int>(std::floor(sx)), iy = static_cast<int>(std::floor(sy));
    if (ix < 0 || iy < 0 || ix + 1 >= cw || iy + 1 >= ch) continue;
    remap[i].offset = (iy * cw + ix) * 4;
    const double fx = sx - ix, fy = sy - iy;
    const double share[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
    int total = 0;
    for (int n = 1; n < 4; ++n)
      total += remap[i].weights[n] = static_cast<std::uint16_t>(std::lround(share[n] * 256.0));
    remap[i].weights[0] = static_cast<std::uint16_t>(256 - total);
  }
}

// OpenGL's clip coordinates from the camera's pixel coordinates, with image row v drawn as framebuffer row v
// so that glReadPixels returns rows top to bottom (pixel centres at integer coordinates, as OpenCV's).
Eigen::Matrix4d clipFromCamera(const CameraIntrinsics& k, double near_mm, double far_mm) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  p(0, 0) = 2.0 * k.fx_px / k.width_px;
  p(0, 2) = 2.0 * (k.cx_px + 0.5) / k.width_px - 1.0;
  p(1, 1) = 2.0 * k.fy_px / k.height_px;
  p(1, 2) = 2.0 * (k.cy_px + 0.5) / k.height_px - 1.0;
  p(2, 2) = (far_mm + near_mm) / (far_mm - near_mm);
  p(2, 3) = -2.0 * far_mm * near_mm / (far_mm - near_mm);
  p(3, 2) = 1.0;
  return p;
}

GLuint makeRenderbuffer(GLenum format, int samples, int w, int h) {
  GLuint id = 0;
  glGenRenderbuffers(1, &id);
  glBindRenderbuffer(GL_RENDERBUFFER, id);
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  return id;
}

}  // namespace

OsMesaRenderer::OsMesaRenderer(const Camera& camera, const RenderSettings& settings)
    : camera_(camera), settings_(settings), gl_(std::make_unique<Gl>()) {
  if (auto problem = cameraProblem(camera))
    throw std::runtime_error("renderer: camera " + camera.name + ": " + *problem);
  if (settings.multisamples < 1 || settings.multisamples > 16)
    throw std::runtime_error("renderer: multisamples must be 1..16");
  planDistortion(camera_, gl_->pinhole, gl_->remap);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            4,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            5,
                            0};
  // Mesa keeps a shader cache in the user's home (found through the password file, not $HOME); a render
  // writes nothing outside the run's folder, and llvmpipe compiles these few shaders in milliseconds.
  setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  gl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!gl_->context)
    throw std::runtime_error(
        "renderer: OSMesa could not create an OpenGL 4.5 core context (is libosmesa6 "
        "the Mesa llvmpipe build?)");
  gl_->makeCurrent();
  gl_->plain = linkProgram(kVertexShader, kPlainFragmentShader);
  gl_->checker = linkProgram(kVertexShader, kCheckerFragmentShader);
  gl_->ribbon = linkProgram(kVertexShader, kRibbonFragmentShader);

  glGenVertexArrays(1, &gl_->vertex_array);
  glBindVertexArray(gl_->vertex_array);
  glGenBuffers(1, &gl_->vertex_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vertex_buffer);
  const int stride = kSceneVertexFloats * sizeof(float);
  const int sizes[] = {3, 3, 4, 3, 4};
  std::size_t offset = 0;
  for (GLuint attribute = 0; attribute < 5; ++attribute) {
    glEnableVertexAttribArray(attribute);
    glVertexAttribPointer(attribute, sizes[attribute], GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offset * sizeof(float)));
    offset += sizes[attribute];
  }

  const int w = gl_->pinhole.intrinsics.width_px, h = gl_->pinhole.intrinsics.height_px;
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min(settings.multisamples, static_cast<int>(max_samples));
  glGenFramebuffers(1, &gl_->multisample_framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->multisample_framebuffer);
  gl_->multisample_colour = makeRenderbuffer(GL_RGBA8, samples, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->multisample_colour);
  gl_->multisample_depth = makeRenderbuffer(GL_DEPTH_COMPONENT24, samples, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, gl_->multisample_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: the multisampled framebuffer is incomplete");
  glGenFramebuffers(1, &gl_->resolve_framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->resolve_framebuffer);
  gl_->resolve_colour = makeRenderbuffer(GL_RGBA8, 1, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, gl_->resolve_colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("renderer: the resolve framebuffer is incomplete");
  gl_->canvas_rgba.resize(static_cast<std::size_t>(w) * h * 4);
}

OsMesaRenderer::~OsMesaRenderer() = default;

namespace {

// The canvas pixels the frame's pixels in `region` are resampled from (the region itself for an
// undistorted camera), as a rectangle of the canvas.
ImageRegion canvasRegion(const ImageRegion& region, const std::vector<RemapTap>& remap, int frame_width,
                         int canvas_width, int canvas_height) {
  if (remap.empty()) return region;
  int x0 = canvas_width, y0 = canvas_height, x1 = -1, y1 = -1;
  for (int v = region.y; v < region.y + region.height; ++v)
    for (int u = region.x; u < region.x + region.width; ++u) {
      const RemapTap& tap = remap[static_cast<std::size_t>(v) * frame_width + u];
      if (tap.offset < 0) continue;
      const int pixel = tap.offset / 4, ix = pixel % canvas_width, iy = pixel / canvas_width;
      x0 = std::min(x0, ix), y0 = std::min(y0, iy), x1 = std::max(x1, ix + 1), y1 = std::max(y1, iy + 1);
    }
  if (x1 < 0) return {};
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace

void OsMesaRenderer::render(const Scene& scene, RgbImage& image, const ImageRegion* requested) {
  Gl& gl = *gl_;
  const int w = camera_.intrinsics.width_px, h = camera_.intrinsics.height_px;
  const ImageRegion region = requested ? requested->clampedTo(w, h) : ImageRegion{0, 0, w, h};
  if (image.width != w || image.height != h) image.resize(w, h);
  if (region.empty()) return;
  gl.makeCurrent();
  const MeshViewpoint viewpoint{camera_.pose.centerMm(), 1.0 / camera_.intrinsics.fx_px};
  buildSceneMesh(scene, settings_.detail, viewpoint, gl.mesh);
  const std::size_t bytes = gl.mesh.vertices.size() * sizeof(float);
  glBindVertexArray(gl.vertex_array);
  glBindBuffer(GL_ARRAY_BUFFER, gl.vertex_buffer);
  if (bytes > gl.buffer_capacity_bytes) {
    gl.buffer_capacity_bytes = std::max(bytes, 2 * gl.buffer_capacity_bytes);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(gl.buffer_capacity_bytes), nullptr, GL_STREAM_DRAW);
  }
  if (bytes > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), gl.mesh.vertices.data());

  const CameraIntrinsics& k = gl.pinhole.intrinsics;
  Eigen::Matrix4d camera_from_world = Eigen::Matrix4d::Identity();
  camera_from_world.topLeftCorner<3, 3>() = camera_.pose.rotation;
  camera_from_world.topRightCorner<3, 1>() = camera_.pose.translation_mm;
  const Eigen::Matrix4f clip =
      (clipFromCamera(k, settings_.near_mm, settings_.far_mm) * camera_from_world).cast<float>();
  const Eigen::Matrix3f rotation = camera_.pose.rotation.cast<float>();

  // Canvas rows are framebuffer rows (clipFromCamera), so the scissor box is the canvas rectangle.
  const ImageRegion box =
      canvasRegion(region, gl.remap, w, k.width_px, k.height_px).clampedTo(k.width_px, k.height_px);
  glBindFramebuffer(GL_FRAMEBUFFER, gl.multisample_framebuffer);
  glViewport(0, 0, k.width_px, k.height_px);
  if (requested) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(box.x, box.y, std::max(box.width, 1), std::max(box.height, 1));
  } else {
    glDisable(GL_SCISSOR_TEST);
  }
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Eigen::Vector3f room_light =
      (camera_.pose.rotation * scene.room_light_direction.normalized()).cast<float>();
  const auto use = [&](const ShaderProgram& program) {
    glUseProgram(program.id);
    glUniformMatrix4fv(program.clip, 1, GL_FALSE, clip.data());  // Eigen is column-major, as GL
    glUniformMatrix3fv(program.rotation, 1, GL_FALSE, rotation.data());
    glUniform1f(program.ambient, scene.ambient);
    glUniform3fv(program.light, 1, room_light.data());
  };
  const SceneMesh& mesh = gl.mesh;
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  use(gl.plain);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.plain_vertex_count));
  if (mesh.checker_vertex_count > 0) {
    use(gl.checker);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(mesh.plain_vertex_count),
                 static_cast<GLsizei>(mesh.checker_vertex_count));
  }
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (mesh.ribbon_vertex_count > 0) {
    use(gl.ribbon);
    glEnable(GL_BLEND);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(mesh.plain_vertex_count + mesh.checker_vertex_count),
                 static_cast<GLsizei>(mesh.ribbon_vertex_count));
  }
  const std::size_t translucent = mesh.vertexCount() - mesh.opaqueVertexCount();
  if (translucent > 0) {
    use(gl.plain);
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glDrawArrays(GL_TRIANGLES, static_cast<GLint>(mesh.opaqueVertexCount()),
                 static_cast<GLsizei>(translucent));
    glDepthMask(GL_TRUE);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.multisample_framebuffer);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl.resolve_framebuffer);
  glBlitFramebuffer(box.x, box.y, box.x + box.width, box.y + box.height, box.x, box.y, box.x + box.width,
                    box.y + box.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, gl.resolve_framebuffer);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, k.width_px);  // the box's rows land where they are in the canvas
  glReadPixels(box.x, box.y, box.width, box.height, GL_RGBA, GL_UNSIGNED_BYTE,
               gl.canvas_rgba.data() + (static_cast<std::size_t>(box.y) * k.width_px + box.x) * 4);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  if (glGetError() != GL_NO_ERROR)
    throw std::runtime_error("renderer: OpenGL reported an error while drawing");

  const std::uint8_t* canvas = gl.canvas_rgba.data();
  if (gl.remap.empty()) {
    for (int v = region.y; v < region.y + region.height; ++v) {
      const std::uint8_t* in = canvas + (static_cast<std::size_t>(v) * w + region.x) * 4;
      std::uint8_t* out = image.row(v) + 3 * region.x;
      for (int u = 0; u < region.width; ++u, in += 4, out += 3)
        out[0] = in[0], out[1] = in[1], out[2] = in[2];
    }
    return;
  }
  const std::size_t row = static_cast<std::size_t>(k.width_px) * 4;
  const std::uint8_t background[3] = {static_cast<std::uint8_t>(std::lround(scene.background.r * 255)),
                                      static_cast<std::uint8_t>(std::lround(scene.background.g * 255)),
                                      static_cast<std::uint8_t>(std::lround(scene.background.b * 255))};
  for (int v = region.y; v < region.y + region.height; ++v) {
    std::uint8_t* out = image.row(v);
    for (int u = region.x; u < region.x + region.width; ++u) {
      const RemapTap& tap = gl.remap[static_cast<std::size_t>(v) * w + u];
      if (tap.offset < 0) {
        std::copy(background, background + 3, out + 3 * u);
        continue;
      }
      const std::uint8_t* a = canvas + tap.offset;
      const std::uint8_t* b = a + row;
      const unsigned w0 = tap.weights[0], w1 = tap.weights[1], w2 = tap.weights[2], w3 = tap.weights[3];
      for (int c = 0; c < 3; ++c)
        out[3 * u + c] =
            static_cast<std::uint8_t>((a[c] * w0 + a[4 + c] * w1 + b[c] * w2 + b[4 + c] * w3 + 128) >> 8);
    }
  }
}

}  // namespace stylet
