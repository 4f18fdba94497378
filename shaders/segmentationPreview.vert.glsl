// Curator preview of the segmentation rules (vertex stage): the atlas UV and a view-space normal
// for a simple headlight shade, so the tinted atlas still reads as a 3D surface.
precision highp float;

uniform mat4 modelViewMatrix;
uniform mat4 projectionMatrix;
uniform mat3 normalMatrix;

in vec3 position;
in vec3 normal;
in vec2 uv;

out vec2 vUv;
out vec3 vNormalView;
out vec3 vPositionView;

void main() {
  vec4 view = modelViewMatrix * vec4(position, 1.0);
  vNormalView = normalMatrix * normal;
  vPositionView = view.xyz;
  vUv = uv;
  gl_Position = projectionMatrix * view;
}
