// What volumetric glassware adds to a container on screen: its printed scale
// (graduations.ts), the meniscus (meniscus-mesh.ts) in a narrow glass, and a burette's stopcock
// (instruments.ts), all in the ContainerMesh's group so they follow the glass. LabView keeps one
// per container that has any of them and syncs it after the container. View only.

import { Color, type Group } from 'three';
import { dyeToLinear } from '../liquid/dye';
import { graduations } from './graduations';
import { MENISCUS_MAX_RADIUS, MeniscusMesh } from './meniscus-mesh';
import { StopcockMesh, type StopcockView } from './instruments';
import type { ContainerView } from './model-types';

const _rgb: number[] = new Array(16).fill(0);

export class VolumetricDecor {
  readonly scale: Group | null;
  readonly meniscus: MeniscusMesh | null;
  stopcock: StopcockMesh | null = null;
  private readonly colour = new Color();

  constructor(
    readonly container: ContainerView,
    private readonly group: Group,
  ) {
    const shape = container.shape;
    this.scale = graduations(shape);
    if (this.scale) group.add(this.scale);
    this.meniscus = shape.scale && shape.profile.maxRadius <= MENISCUS_MAX_RADIUS ? new MeniscusMesh(shape) : null;
    if (this.meniscus) group.add(this.meniscus.mesh);
  }

  /** Glass with a scale or a meniscus to draw. */
  static wanted(c: ContainerView): boolean {
    return !!c.shape.scale || !!c.shape.stopcock;
  }

  addStopcock(view: StopcockView): StopcockMesh {
    this.stopcock = new StopcockMesh(view, this.container.shape);
    this.group.add(this.stopcock.group);
    return this.stopcock;
  }

  sync(): void {
    this.stopcock?.sync();
    if (!this.meniscus) return;
    const c = this.container;
    if (c.mixing?.meanDisplayColour) {
      c.mixing.meanDisplayColour(_rgb);
      this.colour.setRGB(_rgb[0], _rgb[1], _rgb[2]);
    } else {
      c.concentration(_rgb);
      this.colour.setRGB(dyeToLinear(_rgb[0]), dyeToLinear(_rgb[1]), dyeToLinear(_rgb[2]));
    }
    this.meniscus.sync(c, this.colour);
  }
}
