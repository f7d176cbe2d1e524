// The paper towel, drawn (docs/model.md, "Wiping"): a folded square of white paper towel with a
// quilted texture, darker and greyer as it soaks up liquid (its wetness, 0..1, is what it holds
// over its capacity), tinted by the colour of what it took up. Model coordinates, m; its pose
// origin is the middle of its underside.

import { BoxGeometry, CanvasTexture, Color, Group, Mesh, MeshStandardMaterial, SRGBColorSpace } from 'three';
import { TOWEL_SIZE } from '../liquid/films/towel';

const THICK = 0.006;
const DRY = new Color(0xf4f4ef);
const _c = new Color();

function quilt(): CanvasTexture | null {
  if (typeof document === 'undefined') return null;
  const cv = document.createElement('canvas');
  cv.width = cv.height = 64;
  const g = cv.getContext('2d');
  if (!g) return null;
  g.fillStyle = '#ffffff';
  g.fillRect(0, 0, 64, 64);
  g.fillStyle = '#dcdcd6';
  for (let y = 4; y < 64; y += 8) for (let x = (y / 8) % 2 ? 0 : 4; x < 64; x += 8) g.fillRect(x, y, 2, 2);
  const t = new CanvasTexture(cv);
  t.colorSpace = SRGBColorSpace;
  return t;
}

/** The towel's object: a group named by its id; setTowelWetness colours it. */
export function towelMesh(id: string): Group {
  const g = new Group();
  g.name = id;
  const mat = new MeshStandardMaterial({ color: DRY, roughness: 0.95, map: quilt() });
  const m = new Mesh(new BoxGeometry(TOWEL_SIZE, THICK, TOWEL_SIZE), mat);
  m.position.y = THICK / 2;
  m.name = 'towel-body';
  m.userData.pickId = id;
  g.add(m);
  return g;
}

/** Wetness 0..1 and the linear-RGB colour of what it holds. */
export function setTowelWetness(g: Group, wet: number, rgb: ArrayLike<number> | null): void {
  const m = g.getObjectByName('towel-body') as Mesh<BoxGeometry, MeshStandardMaterial> | undefined;
  if (!m) return;
  const w = Math.max(0, Math.min(1, wet));
  _c.setRGB(rgb ? rgb[0] : 0.8, rgb ? rgb[1] : 0.85, rgb ? rgb[2] : 0.9);
  m.material.color.copy(DRY).lerp(_c.multiplyScalar(0.75), w * 0.7);
  m.material.roughness = 0.95 - 0.5 * w;
}
