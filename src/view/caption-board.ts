// The caption strip in VR: the sounds being heard now, in words ("[pouring] [a drop]"), on a
// plane that rides 1 m in front of the eyes and a little below the line of sight, drawn
// over the scene (no depth test), so it is read wherever the learner looks. Not a ray target.
// Empty, it is hidden. The app decides what it says (src/app/access.ts, from LabSound's captions).

import { CanvasBoard } from './canvas-board';

const FONT = "sans-serif, 'Noto Sans CJK JP'";

export class CaptionBoard extends CanvasBoard {
  /** the text shown ('' when hidden) */
  text = '';

  constructor() {
    super('vr-captions', 0.7, 1000, 110, false);
    this.mesh.userData.rayTarget = false;
    this.mesh.material.transparent = true;
    this.mesh.material.depthTest = false;
    this.mesh.material.depthWrite = false;
    this.mesh.renderOrder = 1000;
    // in the camera's frame: 1 m ahead, 0.3 m down (about 17° below the line of sight); the
    // letters about 3 cm high, some 2° of the view, as subtitles in a headset are read
    this.mesh.position.set(0, -0.3, -1);
    this.mesh.rotation.x = 0.29;
    this.mesh.visible = false;
  }

  /** Shows `text` (a repeat of the same draws nothing); '' hides the strip. */
  show(text: string, allowed: boolean): void {
    this.mesh.visible = allowed && text !== '';
    if (text === this.text) return;
    this.text = text;
    const { W, H } = this;
    const ctx = this.canvas.getContext('2d');
    if (!ctx) return;
    ctx.clearRect(0, 0, W, H);
    if (!text) return;
    ctx.font = `bold 64px ${FONT}`;
    const w = Math.min(W, ctx.measureText(text).width + 48);
    ctx.fillStyle = 'rgba(0, 0, 0, 0.72)';
    ctx.fillRect((W - w) / 2, 0, w, H);
    ctx.fillStyle = '#ffffff';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, W / 2, H / 2, W - 24);
    this.texture.needsUpdate = true;
  }
}
