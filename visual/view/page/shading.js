// The renderer's lighting (visual/render/body_shaders.h), per vertex: Blinn-Phong in
// camera space, a key light from above-left-front and a headlight, white highlights,
// the body's colour clamped to 0..1.  Colours go to the canvas as they are (no colour
// management), as the renderer writes them to its PNGs.
import * as THREE from 'three';

const lighting = `
const vec3 key_direction = vec3(-0.408248, 0.408248, 0.816497);
const float key_intensity = 0.65;
const float head_intensity = 0.35;
const float ambient = 0.12;
const float specular_strength = 0.18;
const float shininess = 48.0;
vec3 shade(vec3 color, vec3 n, vec3 v) {
  float diffuse = key_intensity * max(dot(n, key_direction), 0.0) + head_intensity * max(dot(n, v), 0.0);
  float specular = key_intensity * pow(max(dot(n, normalize(key_direction + v)), 0.0), shininess) +
                   head_intensity * pow(max(dot(n, v), 0.0), shininess);
  return min(color * (ambient + diffuse) + vec3(specular_strength * specular), vec3(1.0));
}
`;

const vertexShader = `
uniform vec3 color;
varying vec3 vertex_color;
${lighting}
void main() {
  vec4 p = modelViewMatrix * vec4(position, 1.0);
  gl_Position = projectionMatrix * p;
  // Poses and the view are rigid, so the rotation part transforms normals too.
  vertex_color = shade(color, normalize(mat3(modelViewMatrix) * normal), normalize(-p.xyz));
}
`;

const fragmentShader = `
varying vec3 vertex_color;
void main() { gl_FragColor = vec4(vertex_color, 1.0); }
`;

export function bodyMaterial(rgb) {
  return new THREE.ShaderMaterial({
    uniforms: { color: { value: new THREE.Color(...rgb.map((c) => Math.min(Math.max(c, 0), 1))) } },
    vertexShader,
    fragmentShader,
    side: THREE.FrontSide, // the meshes are counter-clockwise outside; back faces culled
  });
}
