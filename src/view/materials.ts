// Cheap materials for CPU renderers and headsets alike: glass is a Fresnel rim with a fake
// sky reflection (no transmission pass); liquid is clipped in the fragment shader by the
// free-surface plane in cavity-local coordinates, so it stays level however the glass tilts.

import { Color, DoubleSide, ShaderMaterial, Vector3, Vector4 } from 'three';

const glassVert = /* glsl */ `
varying vec3 vN;
varying vec3 vV;
void main() {
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vN = normalize(mat3(modelMatrix) * normal);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const glassFrag = /* glsl */ `
uniform vec3 uTint;
uniform float uHighlight;
varying vec3 vN;
varying vec3 vV;
void main() {
  vec3 n = normalize(vN);
  vec3 v = normalize(vV);
  float c = abs(dot(n, v));
  float fres = 0.06 + 0.94 * pow(1.0 - c, 4.0);
  vec3 r = reflect(-v, n);
  float sky = smoothstep(-0.2, 0.9, r.y);
  float glint = pow(max(0.0, dot(r, normalize(vec3(0.3, 0.9, 0.3)))), 40.0);
  vec3 col = mix(vec3(0.55, 0.6, 0.62), vec3(0.95, 0.97, 1.0), sky) * uTint;
  col = mix(col, vec3(1.0, 0.88, 0.45), uHighlight * fres);
  float a = clamp(fres * (0.85 + uHighlight * 0.5) + glint + 0.05 + uHighlight * 0.06, 0.0, 0.95);
  gl_FragColor = vec4(col + glint, a);
}`;

export function glassMaterial(): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: { uTint: { value: new Color(0.9, 0.96, 1.0) }, uHighlight: { value: 0 } },
    vertexShader: glassVert,
    fragmentShader: glassFrag,
    transparent: true,
    depthWrite: false,
    side: DoubleSide,
  });
}

const liquidVert = /* glsl */ `
uniform float uWall;
varying vec3 vLocal;
varying vec3 vN;
varying vec3 vV;
void main() {
  vLocal = position - vec3(0.0, uWall, 0.0);
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vN = normalize(mat3(modelMatrix) * normal);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const liquidFrag = /* glsl */ `
uniform vec3 uColour;
uniform vec3 uUp;
uniform float uPlane;
uniform float uOpacity;
uniform sampler2D uPlaneTex;
uniform float uUsePlane;
uniform vec4 uPlaneMap; // radius, row height, rows in the texture, rows holding liquid
varying vec3 vLocal;
varying vec3 vN;
varying vec3 vV;
void main() {
  if (dot(uUp, vLocal) > uPlane) discard;
  vec3 n = normalize(vN);
  float c = abs(dot(n, normalize(vV)));
  float depthish = 0.75 + 0.25 * c;
  vec3 base = uColour;
  if (uUsePlane > 0.5) {
    // the interior plane's colour at this point's height and horizontal offset (MODEL.md §3)
    float u = clamp((vLocal.x + uPlaneMap.x) / (2.0 * uPlaneMap.x), 0.0, 1.0);
    float rowsNow = max(uPlaneMap.w, 1.0);
    float v = clamp(vLocal.y / uPlaneMap.y, 0.5, rowsNow - 0.5) / uPlaneMap.z;
    base = texture2D(uPlaneTex, vec2(u, v)).rgb;
  }
  vec3 col = pow(base, vec3(1.0 / 2.2)) * depthish;
  gl_FragColor = vec4(col, uOpacity);
}`;

export function liquidBodyMaterial(wall: number): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: {
      uWall: { value: wall },
      uColour: { value: new Color(0.2, 0.4, 0.9) },
      uUp: { value: new Vector3(0, 1, 0) },
      uPlane: { value: 0 },
      uOpacity: { value: 0.88 },
      uPlaneTex: { value: null },
      uUsePlane: { value: 0 },
      uPlaneMap: { value: new Vector4(1, 1, 1, 1) },
    },
    vertexShader: liquidVert,
    fragmentShader: liquidFrag,
    transparent: true,
    side: DoubleSide,
  });
}
