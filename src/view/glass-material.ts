// The glass of a container (with transmission, refraction, thickness and a rim
// highlight), readable against any background: a faint green-grey body (what its thickness
// absorbs), the room's Fresnel reflection towards the silhouette and a bright ring on the rim
// seen end-on. At the silhouette the eye looks along the wall:
// - at the high quality level on a screen (the Backdrop is on), that band is traced: the eye's
//   ray is refracted into the wall (n = 1.5), totally reflected at the inner surface (a ray whose
//   distance from the axis b exceeds the inner radius cannot leave into the cavity: n·sin α =
//   b / r_inner > 1), refracted out through the outer surface again, and the picture behind is read
//   where that ray lands 0.25 m on, tinted by the glass along the path; so the edge shows the room
//   bent sideways through the wall, as a real beaker's does, and the rest of the wall (whose shift
//   face-on is well under a pixel for a 1.5 mm wall) blends as below;
// - otherwise (medium and low, a headset, the loupe) a dark line stands for it, so an edge shows
//   light on dark and dark on light.
// Units: the container frame, m (origin at the outer base centre, y up).

import { Color, DoubleSide, Matrix4, ShaderMaterial } from 'three';
import type { BackdropUniforms } from './backdrop';
import { BACKDROP_GLSL, noBackdrop } from './materials';

/** what the vertex shader hands the fragment shader (declared in both) */
const VARYINGS = /* glsl */ `
varying vec3 vN;
varying vec3 vV;
varying float vY;
varying vec3 vPos;
varying vec3 vNl;
varying vec3 vCamL;
`;

const glassVert = /* glsl */ `
${VARYINGS}void main() {
  vec4 wp = modelMatrix * vec4(position, 1.0);
  vN = normalize(mat3(modelMatrix) * normal);
  vV = cameraPosition - wp.xyz;
  vY = position.y;
  vPos = position;
  vNl = normal;
  vCamL = (inverse(modelMatrix) * vec4(cameraPosition, 1.0)).xyz;
  gl_Position = projectionMatrix * viewMatrix * wp;
}`;

const glassFrag = /* glsl */ `
uniform vec3 uTint;
uniform float uHighlight;
uniform float uTop;
uniform mat4 uModelM;
${BACKDROP_GLSL}
const float N_GLASS = 1.5;
${VARYINGS}// how far along d from o (horizontal distance from the axis of radius r) the ray meets the
// vertical cylinder of radius r: the nearer crossing, or the farther one from inside; 0 if none
float toCylinder(vec3 o, vec3 d, float r, bool far) {
  float a = dot(d.xz, d.xz);
  if (a < 1e-10) return 0.0;
  float b = dot(o.xz, d.xz);
  float disc = b * b - a * (dot(o.xz, o.xz) - r * r);
  if (disc < 0.0) return 0.0;
  float s = sqrt(disc);
  return max(0.0, (far ? -b + s : -b - s) / a);
}
// the silhouette band traced through the wall (see the file's header); false where the eye's
// ray reaches the cavity (then the wall blends as at the other levels)
bool throughWall(out vec3 seen, out float pathL) {
  vec3 p = vPos;
  float R = length(p.xz);
  vec3 nl = normalize(vNl);
  if (R < 2.0 * uWall || abs(nl.y) > 0.7 || dot(nl.xz, p.xz) <= 0.0) return false;
  vec3 d = normalize(p - vCamL);
  vec3 nOut = vec3(p.x / R, 0.0, p.z / R);
  if (dot(d, nOut) >= 0.0) return false;
  float dl = length(d.xz);
  float b = dl > 1e-5 ? abs(p.x * d.z - p.z * d.x) / dl : 0.0;
  float ri = R - uWall;
  if (b <= ri) return false;
  vec3 d1 = refract(d, nOut, 1.0 / N_GLASS);
  float t1 = toCylinder(p, d1, ri, false);
  vec3 q1 = p + d1 * t1;
  vec3 ni = normalize(vec3(q1.x, 0.0, q1.z) + vec3(1e-7, 0.0, 0.0));
  vec3 d2 = refract(d1, ni, N_GLASS);
  if (dot(d2, d2) < 1e-6) d2 = reflect(d1, ni);
  float t2 = toCylinder(q1, d2, R, true);
  vec3 q2 = q1 + d2 * t2;
  vec3 no = normalize(vec3(q2.x, 0.0, q2.z) + vec3(1e-7, 0.0, 0.0));
  vec3 de = refract(d2, -no, N_GLASS);
  if (dot(de, de) < 1e-6) de = reflect(d2, -no);
  pathL = t1 + t2;
  seen = backdropAt(q2 + de * 0.25 - vec3(0.0, uWall, 0.0));
  return true;
}
void main() {
  vec3 n = normalize(vN);
  vec3 v = normalize(vV);
  float c = abs(dot(n, v));
  float fres = 0.05 + 0.95 * pow(1.0 - c, 4.0);
  vec3 r = reflect(-v, n);
  float sky = smoothstep(-0.2, 0.9, r.y);
  float glint = pow(max(0.0, dot(r, normalize(vec3(0.3, 0.9, 0.3)))), 40.0);
  vec3 env = mix(vec3(0.5, 0.53, 0.55), vec3(0.96, 0.98, 1.0), sky) * uTint;
  // the rim, seen end-on: a bright ring
  float rim = smoothstep(uTop - 1.6 * uWall, uTop - 0.2 * uWall, vY);
  vec3 behind;
  float L;
  if (uBackdropOn > 0.5 && rim < 0.5 && throughWall(behind, L)) {
    // the room bent through the wall, tinted green-grey along the path (to 1/e over 2 cm of glass)
    vec3 seen = displayed(behind * exp(-vec3(0.09, 0.035, 0.05) * (L / 0.004)));
    vec3 col = mix(seen, pow(env, vec3(1.0 / 2.2)), clamp(fres * 0.5, 0.0, 0.6));
    col = mix(col, vec3(1.0, 0.88, 0.45), uHighlight * fres);
    gl_FragColor = vec4(col + glint, 1.0);
    return;
  }
  // the body: thickness tints what is behind a little
  vec3 col = vec3(0.8, 0.88, 0.86);
  float a = 0.07;
  // towards the silhouette, the room's reflection
  float refl = smoothstep(0.6, 0.25, c);
  col = mix(col, env, refl);
  a = mix(a, 0.55, refl);
  // at the silhouette, a dark line (total internal reflection in the wall) where it is not traced
  float dark = smoothstep(0.26, 0.08, c) * (1.0 - uBackdropOn);
  col = mix(col, vec3(0.02, 0.03, 0.035), dark);
  a = mix(a, 0.95, dark);
  col = mix(col, vec3(1.0), rim * 0.85);
  a = max(a, rim * 0.8);
  col = mix(col, vec3(1.0, 0.88, 0.45), uHighlight * max(fres, rim));
  a = clamp(a + glint + uHighlight * (0.1 + 0.4 * fres), 0.0, 0.95);
  gl_FragColor = vec4(pow(col, vec3(1.0 / 2.2)) + glint, a);
}`;

/** The glass of a container: `top` its rim height in the container frame, `wall` its thickness, m;
 * `backdrop` the shared refraction picture (its silhouette is traced through the wall while on). */
export function glassMaterial(top = 0.1, wall = 0.0015, backdrop: BackdropUniforms = noBackdrop()): ShaderMaterial {
  return new ShaderMaterial({
    uniforms: { ...backdrop, uModelM: { value: new Matrix4() }, uTint: { value: new Color(0.9, 0.96, 1.0) }, uHighlight: { value: 0 }, uTop: { value: top }, uWall: { value: wall } },
    vertexShader: glassVert,
    fragmentShader: glassFrag,
    transparent: true,
    depthWrite: false,
    side: DoubleSide,
  });
}
