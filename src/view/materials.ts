// Cheap materials for CPU renderers and headsets alike (the glass's own is glass-material.ts): liquid is clipped in the
// fragment shader by the free-surface plane in cavity-local coordinates (plus the meniscus at
// the wall), so it stays level however the glass tilts, and absorbs along the eye's path
// through it (Beer–Lambert), scattering when turbid. At the high quality level on a screen the
// liquid refracts the scene behind it (REFRACT_GLSL, src/view/backdrop.ts); otherwise it blends.

import { type BufferGeometry, Color, DoubleSide, Matrix4, type Mesh, ShaderMaterial, Vector2, Vector3, Vector4 } from 'three';
import type { BackdropUniforms } from './backdrop';

/** capillary rise of the meniscus at the wall for water on clean glass, m, and its decay length (the capillary length) */
export const MENISCUS_M = 0.0022;
export const CAPILLARY_M = 0.0027;

/**
 * GLSL: the path (m) a ray from p along d travels inside the liquid before it leaves through
 * the wall (the cavity's radius at p's height, as a cylinder), the free surface or the floor.
 * Needs uR[], uH, uUp, uPlane and radiusAt() declared before it.
 */
export const PATH_GLSL = /* glsl */ `
float pathInside(vec3 p, vec3 d) {
  float R = radiusAt(clamp(p.y, 0.0, uH)) + 0.0005;
  float t = 0.5;
  vec2 o = p.xz;
  vec2 dd = d.xz;
  float a = dot(dd, dd);
  if (a > 1e-8) {
    float b = dot(o, dd);
    float c = dot(o, o) - R * R;
    float disc = b * b - a * c;
    if (disc > 0.0) t = min(t, max(0.0, (-b + sqrt(disc)) / a));
  }
  float du = dot(uUp, d);
  if (du > 1e-5) t = min(t, max(0.0, (uPlane - dot(uUp, p)) / du));
  if (d.y < -1e-5) t = min(t, max(0.0, -p.y / d.y));
  return t;
}`;

/**
 * GLSL: Beer–Lambert. `base` is the liquid's transmittance through the reference path uRef
 * (the colour the chemistry solved for the glass's width), so through a path L it is
 * base^(L / uRef): deeper is darker. Turbid liquid scatters its own colour back.
 * Returns rgb (linear) and alpha.
 */
export const ABSORB_GLSL = /* glsl */ `
vec4 absorbAlong(vec3 base, float L, float turbid) {
  vec3 T = pow(clamp(base, vec3(1e-3), vec3(1.0)), vec3(L / uRef));
  float tMin = min(T.r, min(T.g, T.b));
  vec3 col = T * vec3(0.9, 0.93, 0.96);
  col = mix(col, base * 0.92 + 0.06, turbid);
  float alpha = min(0.95, 0.16 + 0.82 * (1.0 - tMin));
  alpha = max(alpha, min(0.96, 0.3 + 0.66 * turbid));
  return vec4(col, alpha);
}`;

/**
 * GLSL: the scene behind the glassware (src/view/backdrop.ts), shared by the liquid's and the
 * glass's refraction: its uniforms, `backdropAt(p)` (the picture where the cavity-local point p
 * projects on the screen, linear light) and `displayed()`, the renderer's output transform
 * (Khronos PBR Neutral tone mapping, then the sRGB transfer), so what is seen through matches what
 * is seen beside it. Needs uModelM (the mesh's model matrix) declared before it.
 */
export const BACKDROP_GLSL = /* glsl */ `
uniform sampler2D uBackdrop;
uniform float uBackdropOn;
uniform vec2 uBackdropSize;
uniform mat4 projectionMatrix;
uniform float uWall;
vec3 pbrNeutral(vec3 c) {
  float x = min(c.r, min(c.g, c.b));
  c -= x < 0.08 ? x - 6.25 * x * x : 0.04;
  float peak = max(c.r, max(c.g, c.b));
  if (peak < 0.76) return c;
  float k = 0.24;
  float top = 1.0 - k * k / (peak + k - 0.76);
  c *= top / peak;
  return mix(c, vec3(top), 1.0 - 1.0 / (0.15 * (peak - top) + 1.0));
}
vec3 displayed(vec3 linear) {
  vec3 c = clamp(pbrNeutral(linear), 0.0, 1.0);
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, 12.92 * c, vec3(lessThanEqual(c, vec3(0.0031308))));
}
vec3 backdropAt(vec3 pLocal) {
  vec4 clip = projectionMatrix * viewMatrix * uModelM * vec4(pLocal + vec3(0.0, uWall, 0.0), 1.0);
  vec2 uv = clip.xy / max(clip.w, 1e-4) * 0.5 + 0.5;
  return texture2D(uBackdrop, clamp(uv, vec2(0.002), vec2(0.998))).rgb;
}
`;

/**
 * GLSL: refraction through the liquid (src/view/backdrop.ts). `seenThrough(p, d, nIn, L)` bends
 * the eye's ray d at the entry point p (cavity-local, nIn the entry surface's normal facing the
 * eye) into the liquid (n = 1.333), follows it to where it leaves (pathInside: wall, floor or
 * free surface), bends it out again (or reflects it there when it is totally reflected) and
 * returns the scene behind at 0.25 m past the exit point, in linear light; L is the path inside,
 * for Beer–Lambert. Needs PATH_GLSL and uModelM (the mesh's model matrix; cavity-local is the mesh's frame less uWall in y) declared before it.
 */
export const REFRACT_GLSL = /* glsl */ `
${BACKDROP_GLSL}
const float N_LIQUID = 1.333;
// how much of what a refracting liquid shows is the room's light reflected inside it (the walls'
// total internal reflection, the meniscus) rather than the scene straight behind: without it a
// pale solution on the dark bench reads as dark, which real glass lit from a window does not
const float ROOM_SHARE = 0.45;
vec3 seenThrough(vec3 p, vec3 d, vec3 nIn, out float L) {
  vec3 dr = refract(d, nIn, 1.0 / N_LIQUID);
  if (dot(dr, dr) < 1e-6) dr = d;
  L = pathInside(p, dr);
  vec3 q = p + dr * L;
  vec3 nOut = q.y < 0.0008 ? vec3(0.0, -1.0, 0.0) : dot(uUp, q) > uPlane - 0.0003 ? uUp : normalize(vec3(q.x, 0.0, q.z) + vec3(1e-6, 0.0, 0.0));
  vec3 de = refract(dr, -nOut, N_LIQUID);
  if (dot(de, de) < 1e-6) de = reflect(dr, -nOut);
  return backdropAt(q + de * 0.25);
}
vec3 transmittance(vec3 base, float L) {
  return pow(clamp(base, vec3(1e-3), vec3(1.0)), vec3(L / uRef));
}`;

export const RADIUS_GLSL = (samples: number) => /* glsl */ `
uniform float uR[${samples}];
uniform float uH;
float radiusAt(float h) {
  float f = clamp(h / uH, 0.0, 1.0) * float(${samples - 1});
  int i = int(min(floor(f), float(${samples - 2})));
  return mix(uR[i], uR[i + 1], f - float(i));
}`;

const SAMPLES = 32;

const liquidVert = /* glsl */ `
uniform float uWall;
varying vec3 vLocal;
varying vec3 vCam;
varying vec3 vN;
varying vec3 vV;
void main() {
  vLocal = position - vec3(0.0, uWall, 0.0);
  vCam = (inverse(modelMatrix) * vec4(cameraPosition, 1.0)).xyz - vec3(0.0, uWall, 0.0);
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vN = normalize(mat3(modelMatrix) * normal);
  vV = cameraPosition - wp.xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const liquidFrag = /* glsl */ `
uniform vec3 uColour;
uniform vec3 uUp;
uniform float uPlane;
uniform float uMeniscus;
uniform float uRef;
uniform float uTurbid;
uniform sampler2D uPlaneTex;
uniform float uUsePlane;
uniform vec4 uPlaneMap; // radius, row height, rows in the texture, rows holding liquid
${RADIUS_GLSL(SAMPLES)}
uniform mat4 uModelM;
${PATH_GLSL}
${ABSORB_GLSL}
${REFRACT_GLSL}
varying vec3 vLocal;
varying vec3 vCam;
varying vec3 vN;
varying vec3 vV;
void main() {
  float lvl = dot(uUp, vLocal);
  // the meniscus: at the wall the liquid climbs uMeniscus above the plane
  if (lvl > uPlane + uMeniscus) discard;
  vec3 d = normalize(vLocal - vCam);
  // only where the eye's ray enters the liquid: the far wall is seen through it (or through the surface)
  bool floorFace = vLocal.y < 0.0008;
  bool entering = floorFace ? d.y > 0.0 : dot(vLocal.xz, d.xz) < 0.0;
  if (!entering) discard;
  vec3 base = uColour;
  if (uUsePlane > 0.5) {
    // the interior plane's colour at this point's height and horizontal offset (MODEL.md §3)
    float u = clamp((vLocal.x + uPlaneMap.x) / (2.0 * uPlaneMap.x), 0.0, 1.0);
    float rowsNow = max(uPlaneMap.w, 1.0);
    float v = clamp(vLocal.y / uPlaneMap.y, 0.5, rowsNow - 0.5) / uPlaneMap.z;
    base = texture2D(uPlaneTex, vec2(u, v)).rgb;
  }
  vec3 n = normalize(vN);
  float ndv = abs(dot(n, normalize(vV)));
  // the meniscus band: light caught in the curved film at the wall
  float band = smoothstep(uPlane - 0.0012, uPlane + uMeniscus, lvl);
  vec4 c = absorbAlong(base, pathInside(vLocal, d), uTurbid);
  if (uBackdropOn > 0.5) {
    // what is behind, bent by the liquid (a full glass is a cylinder lens) and absorbed along the
    // real path, plus the room's light the walls and the meniscus reflect inside (ROOM_SHARE)
    vec3 nIn = floorFace ? vec3(0.0, -1.0, 0.0) : normalize(vec3(vLocal.x, 0.0, vLocal.z) + vec3(1e-6, 0.0, 0.0));
    float L;
    vec3 behind = seenThrough(vLocal, d, nIn, L);
    vec3 seen = displayed(mix(behind * transmittance(base, L), base * 0.92 + 0.06, uTurbid));
    vec3 room = pow(c.rgb * (0.8 + 0.2 * ndv), vec3(1.0 / 2.2));
    float fres = 0.02 + 0.98 * pow(1.0 - ndv, 5.0);
    vec3 col = mix(mix(seen, room, ROOM_SHARE), vec3(0.93, 0.95, 0.97), fres * 0.6) + band * vec3(0.16, 0.17, 0.18);
    gl_FragColor = vec4(col, 1.0);
    return;
  }
  vec3 col = c.rgb * (0.8 + 0.2 * ndv) + band * vec3(0.16, 0.17, 0.18);
  gl_FragColor = vec4(pow(col, vec3(1.0 / 2.2)), max(c.a, band * 0.55));
}`;

/** Refraction off, for a material drawn without a Backdrop. */
export function noBackdrop(): BackdropUniforms {
  return { uBackdrop: { value: null }, uBackdropOn: { value: 0 }, uBackdropSize: { value: new Vector2(1, 1) } };
}

/** Keeps a refracting material's uModelM equal to its mesh's world matrix (updated just before the draw). */
export function trackModelMatrix(mesh: Mesh<BufferGeometry, ShaderMaterial>): void {
  const m = mesh.material.uniforms.uModelM.value as Matrix4;
  mesh.onBeforeRender = () => {
    m.copy(mesh.matrixWorld);
  };
}

/** The liquid body of a glass: `radii` the cavity profile resampled (32), `ref` the colour's reference path, m; `backdrop` the shared refraction picture. */
export function liquidBodyMaterial(wall: number, radii: Float32Array, height: number, ref: number, backdrop: BackdropUniforms = noBackdrop()): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: {
      ...backdrop,
      uModelM: { value: new Matrix4() },
      uWall: { value: wall },
      uColour: { value: new Color(0.2, 0.4, 0.9) },
      uUp: { value: new Vector3(0, 1, 0) },
      uPlane: { value: 0 },
      uMeniscus: { value: MENISCUS_M },
      uRef: { value: ref },
      uTurbid: { value: 0 },
      uPlaneTex: { value: null },
      uUsePlane: { value: 0 },
      uPlaneMap: { value: new Vector4(1, 1, 1, 1) },
      uR: { value: Array.from(radii) },
      uH: { value: height },
    },
    vertexShader: liquidVert,
    fragmentShader: liquidFrag,
    transparent: true,
    side: DoubleSide,
  });
}
