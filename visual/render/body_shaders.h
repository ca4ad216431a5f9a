#pragma once
// GLSL for the bodies and the floor grid: Blinn-Phong in camera space with a key light
// (above, left, in front of the camera) and a weaker headlight that fills whatever the
// key leaves dark, so no face of a body ever turns black against the background.  A
// body's colour is its diffuse colour; the highlight is white and kept small so that a
// pixel keeps its body's hue (the rendering tests check hues).  `lit == 0` draws flat
// colour (grid lines have no normal).

namespace bondsim::visual::shaders {

inline constexpr const char* body_vertex = R"glsl(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 model_view;
uniform mat4 projection;
out vec3 view_position;
out vec3 view_normal;
void main() {
  vec4 p = model_view * vec4(position, 1.0);
  view_position = p.xyz;
  // Poses and the view are rigid, so the rotation part transforms normals too.
  view_normal = mat3(model_view) * normal;
  gl_Position = projection * p;
}
)glsl";

inline constexpr const char* body_fragment = R"glsl(#version 330 core
in vec3 view_position;
in vec3 view_normal;
uniform vec3 color;
uniform int lit;
out vec4 frag_color;

const vec3 key_direction = vec3(-0.408248, 0.408248, 0.816497);  // normalize(-1, 1, 2)
const float key_intensity = 0.65;
const float head_intensity = 0.35;
const float ambient = 0.12;
const float specular_strength = 0.18;
const float shininess = 48.0;

void main() {
  if (lit == 0) {
    frag_color = vec4(color, 1.0);
    return;
  }
  vec3 n = normalize(view_normal);
  if (!gl_FrontFacing) n = -n;  // inside faces, seen when culling is off
  vec3 v = normalize(-view_position);
  float diffuse = key_intensity * max(dot(n, key_direction), 0.0) +
                  head_intensity * max(dot(n, v), 0.0);
  float specular = key_intensity * pow(max(dot(n, normalize(key_direction + v)), 0.0), shininess) +
                   head_intensity * pow(max(dot(n, v), 0.0), shininess);
  vec3 c = color * (ambient + diffuse) + vec3(specular_strength * specular);
  frag_color = vec4(min(c, vec3(1.0)), 1.0);
}
)glsl";

}  // namespace bondsim::visual::shaders
