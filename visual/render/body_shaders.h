#pragma once
// GLSL for the bodies and the floor grid: Blinn-Phong in camera space with a key light
// (above, left, in front of the camera) and a weaker headlight that fills whatever the
// key leaves dark, so no face of a body ever turns black against the background.  A
// body's colour is its diffuse colour; the highlight is white and kept small, so a pixel
// keeps its body's hue (shading scales the colour and adds grey; the rendering tests
// check hues).  `lit == 0` draws flat colour (grid lines have no normal).
//
// Two programs with the same lighting: per vertex (Gouraud: the fragment shader only
// writes the interpolated colour) and per pixel (Phong).  On llvmpipe the fragment
// shader is most of the cost of a frame, and per-vertex lighting was measured ~40 %
// cheaper per frame for the IRB 1600 (docs/rendering.md); on these CAD parts (flat
// faces, 16-sided cylinders) the pictures differ only inside specular highlights.

namespace bondsim::visual::shaders {

#define BONDSIM_LIGHTING_GLSL                                                            \
  "const vec3 key_direction = vec3(-0.408248, 0.408248, 0.816497);  // normalize(-1,1,2)\n" \
  "const float key_intensity = 0.65;\n"                                                   \
  "const float head_intensity = 0.35;\n"                                                  \
  "const float ambient = 0.12;\n"                                                         \
  "const float specular_strength = 0.18;\n"                                               \
  "const float shininess = 48.0;\n"                                                       \
  "vec3 shade(vec3 color, vec3 n, vec3 v) {\n"                                            \
  "  float diffuse = key_intensity * max(dot(n, key_direction), 0.0) +\n"                 \
  "                  head_intensity * max(dot(n, v), 0.0);\n"                             \
  "  float specular = key_intensity * pow(max(dot(n, normalize(key_direction + v)), 0.0), shininess) +\n" \
  "                   head_intensity * pow(max(dot(n, v), 0.0), shininess);\n"            \
  "  return min(color * (ambient + diffuse) + vec3(specular_strength * specular), vec3(1.0));\n" \
  "}\n"

// Per vertex: lighting in the vertex shader.
inline constexpr const char* gouraud_vertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "layout(location = 1) in vec3 normal;\n"
    "uniform mat4 model_view;\n"
    "uniform mat4 projection;\n"
    "uniform vec3 color;\n"
    "uniform int lit;\n"
    "out vec3 vertex_color;\n" BONDSIM_LIGHTING_GLSL
    "void main() {\n"
    "  vec4 p = model_view * vec4(position, 1.0);\n"
    "  gl_Position = projection * p;\n"
    // Poses and the view are rigid, so the rotation part transforms normals too.
    "  vertex_color = lit == 0 ? color : shade(color, normalize(mat3(model_view) * normal), normalize(-p.xyz));\n"
    "}\n";

inline constexpr const char* gouraud_fragment =
    "#version 330 core\n"
    "in vec3 vertex_color;\n"
    "out vec4 frag_color;\n"
    "void main() { frag_color = vec4(vertex_color, 1.0); }\n";

// Per pixel: normals interpolated, lighting in the fragment shader.
inline constexpr const char* phong_vertex =
    "#version 330 core\n"
    "layout(location = 0) in vec3 position;\n"
    "layout(location = 1) in vec3 normal;\n"
    "uniform mat4 model_view;\n"
    "uniform mat4 projection;\n"
    "out vec3 view_position;\n"
    "out vec3 view_normal;\n"
    "void main() {\n"
    "  vec4 p = model_view * vec4(position, 1.0);\n"
    "  view_position = p.xyz;\n"
    "  view_normal = mat3(model_view) * normal;\n"
    "  gl_Position = projection * p;\n"
    "}\n";

inline constexpr const char* phong_fragment =
    "#version 330 core\n"
    "in vec3 view_position;\n"
    "in vec3 view_normal;\n"
    "uniform vec3 color;\n"
    "uniform int lit;\n"
    "out vec4 frag_color;\n" BONDSIM_LIGHTING_GLSL
    "void main() {\n"
    "  if (lit == 0) { frag_color = vec4(color, 1.0); return; }\n"
    "  vec3 n = normalize(view_normal);\n"
    "  if (!gl_FrontFacing) n = -n;  // inside faces, seen when culling is off\n"
    "  frag_color = vec4(shade(color, n, normalize(-view_position)), 1.0);\n"
    "}\n";

#undef BONDSIM_LIGHTING_GLSL

}  // namespace bondsim::visual::shaders
