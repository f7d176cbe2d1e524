// A desktop camera that orbits a point on the bench within limits: it cannot go under the
// bench, behind the wall, or too close or far. Angles in radians, distances in metres.

import type { PerspectiveCamera } from 'three';

export const ORBIT_LIMITS = {
  minDistance: 0.3,
  maxDistance: 1.6,
  minPolar: 0.35,
  maxPolar: 1.45,
  maxAzimuth: 1.3,
} as const;

export class OrbitCamera {
  azimuth = 0;
  polar = 0.95;
  distance = 1.05;
  constructor(
    private readonly camera: PerspectiveCamera,
    /** the orbit centre in world (scene) coordinates */
    readonly target: { x: number; y: number; z: number },
    /** the distance it starts at and a reset returns to, m */
    private readonly home = 1.05,
  ) {
    this.distance = home;
    this.apply();
  }

  rotate(dAzimuth: number, dPolar: number): void {
    const L = ORBIT_LIMITS;
    this.azimuth = clamp(this.azimuth + dAzimuth, -L.maxAzimuth, L.maxAzimuth);
    this.polar = clamp(this.polar + dPolar, L.minPolar, L.maxPolar);
    this.apply();
  }

  zoom(factor: number): void {
    this.distance = clamp(this.distance * factor, ORBIT_LIMITS.minDistance, ORBIT_LIMITS.maxDistance);
    this.apply();
  }

  reset(): void {
    this.azimuth = 0;
    this.polar = 0.95;
    this.distance = this.home;
    this.apply();
  }

  apply(): void {
    const t = this.target;
    const s = Math.sin(this.polar);
    this.camera.position.set(t.x + this.distance * s * Math.sin(this.azimuth), t.y + this.distance * Math.cos(this.polar), t.z + this.distance * s * Math.cos(this.azimuth));
    this.camera.lookAt(t.x, t.y, t.z);
  }
}

function clamp(v: number, lo: number, hi: number): number {
  return Math.max(lo, Math.min(hi, v));
}
