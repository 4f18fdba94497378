// FugitiveMaterial vertex stage: world-space position, normal and (with USE_TANGENT) tangent for
// per-pixel shading in world space. The uniforms and attributes are the ones three.js fills.
precision highp float;

uniform mat4 modelMatrix;
uniform mat4 viewMatrix;
uniform mat4 projectionMatrix;

in vec3 position;
in vec3 normal;
in vec2 uv;
#ifdef USE_TANGENT
in vec4 tangent;
out vec4 vTangentWorld;
#endif

out vec3 vPositionWorld;
out vec3 vNormalWorld;
out vec2 vUv;
#ifdef MODEL_UV1
in vec2 uv1; // TEXCOORD_1, read by the model's own maps (modelPbr.glsl)
out vec2 vUv1;
#endif

void main() {
  vec4 world = modelMatrix * vec4(position, 1.0);
  mat3 m = mat3(modelMatrix);
  // Inverse transpose keeps normals perpendicular under non-uniform scale.
  vNormalWorld = inverse(transpose(m)) * normal;
#ifdef USE_TANGENT
  vTangentWorld = vec4(m * tangent.xyz, tangent.w);
#endif
  vPositionWorld = world.xyz;
  vUv = uv;
#ifdef MODEL_UV1
  vUv1 = uv1;
#endif
  gl_Position = projectionMatrix * viewMatrix * world;
}
