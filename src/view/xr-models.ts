// The learner's controllers and hands in VR: three's XRControllerModelFactory (the Quest's
// Touch Plus controllers, with their buttons animated) and XRHandModelFactory (skinned hand
// meshes), loaded — three's GLTF loader included — only when a session starts, from the input
// profiles vendored in public/xr/profiles (no CDN: offline, under the CSP). A source that
// connected before the factories arrived is replayed to them.

import { type Group, type Object3D, TextureLoader, type XRHandSpace } from 'three';

export const PROFILES_PATH = 'xr/profiles';

export class XRModels {
  private loading: Promise<void> | null = null;
  /** the controller models (one per grip) and hand models (one per hand space), once loaded */
  readonly controllers: Object3D[] = [];
  readonly hands: Object3D[] = [];

  constructor(
    private readonly grips: readonly Group[],
    private readonly handSpaces: readonly XRHandSpace[],
    /** the input source each index has now (null: none) */
    private readonly sourceOf: (i: number) => XRInputSource | null,
  ) {}

  /** Loads the factories once and attaches the models; later calls return the same promise. */
  load(): Promise<void> {
    if (!this.loading) this.loading = this.attach();
    return this.loading;
  }

  private async attach(): Promise<void> {
    const [{ XRControllerModelFactory }, { XRHandModelFactory }, { GLTFLoader }] = await Promise.all([
      import('three/examples/jsm/webxr/XRControllerModelFactory.js'),
      import('three/examples/jsm/webxr/XRHandModelFactory.js'),
      import('three/examples/jsm/loaders/GLTFLoader.js'),
    ]);
    // The glTF parser decodes embedded images with ImageBitmapLoader, which fetch()es a blob:
    // URL — refused by the CSP's connect-src 'self'. A plugin switches each parser to the
    // TextureLoader (an <img>, allowed by img-src blob:), so the CSP stays as strict as it is.
    // (One loader per factory: each sets its loader's path.)
    const loader = () => {
      const l = new GLTFLoader();
      l.register((parser) => {
        (parser as unknown as { textureLoader: unknown }).textureLoader = new TextureLoader(parser.options.manager);
        return { name: 'meniscus_csp_textures' };
      });
      return l;
    };
    const base = new URL(PROFILES_PATH, document.baseURI).href;
    const cf = new XRControllerModelFactory(loader()).setPath(base);
    // (three's hand mesh model only sets the path on a loader it makes itself)
    const hands = `${base}/generic-hand/`;
    const hf = new XRHandModelFactory(loader().setPath(hands)).setPath(hands);
    for (let i = 0; i < this.grips.length; i++) {
      const grip = this.grips[i];
      const hand = this.handSpaces[i];
      const cm = cf.createControllerModel(grip);
      grip.add(cm);
      this.controllers.push(cm);
      const hm = hf.createHandModel(hand, 'mesh');
      hand.add(hm);
      this.hands.push(hm);
      const s = this.sourceOf(i);
      if (s) {
        grip.dispatchEvent({ type: 'connected', data: s } as never);
        hand.dispatchEvent({ type: 'connected', data: s } as never);
      }
    }
  }

  /** how many controller and hand models have their meshes loaded (for tests) */
  loaded(): { controllers: number; hands: number } {
    const has = (o: Object3D) => {
      let meshes = 0;
      o.traverse((c) => {
        if ((c as { isMesh?: boolean }).isMesh) meshes++;
      });
      return meshes > 0;
    };
    return { controllers: this.controllers.filter(has).length, hands: this.hands.filter(has).length };
  }
}
