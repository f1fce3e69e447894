// Mouse tools on the canvas.
// Pull: Shift + left-drag (or the "pull" mode) picks the surface vertex under the
// cursor and drags a spring target in the plane through it that faces the camera:
// grab, then drag messages, release on mouse up.
// Press: Ctrl/Alt + left-drag (or the "press" mode) puts the spherical indenter on
// the surface point under the cursor, touching it along the surface normal;
// dragging down pushes it in, sideways slides it; press messages, release on up.

import * as THREE from 'three';

/** Pixels of vertical drag per indenter radius of depth. */
const PIXELS_PER_RADIUS = 120;

export class Picker {
  /**
   * @param {import('./scene.js').View} view
   * @param {(message:object) => boolean} send sends a client message
   * @param {{mode:string, radius:number}} settings live GUI values: mode 'orbit'|'pull'|'press', indenter radius (m)
   */
  constructor(view, send, settings) {
    this.view = view;
    this.send = send;
    this.settings = settings;
    this.raycaster = new THREE.Raycaster();
    this.vertexIds = [];
    /** Surface index of the vertex last grabbed (kept after release, for the plots); -1: none. */
    this.picked = -1;
    this.drag = null;
    const canvas = view.canvas;
    canvas.addEventListener('pointerdown', (e) => this.down(e), { capture: true });
    canvas.addEventListener('pointermove', (e) => this.move(e));
    canvas.addEventListener('pointerup', (e) => this.up(e));
    canvas.addEventListener('pointercancel', (e) => this.up(e));
  }

  /** A new scene: surface index -> vertex id table; tools are gone. */
  setScene(scene) {
    this.vertexIds = scene.surface_vertices;
    this.picked = -1;
    this.drag = null;
    this.view.showSpring(-1);
    this.view.showIndenter(null);
  }

  toolFor(event) {
    if (event.button !== 0) return null;
    if (event.shiftKey || this.settings.mode === 'pull') return 'pull';
    if (event.ctrlKey || event.altKey || this.settings.mode === 'press') return 'press';
    return null;
  }

  /** The surface hit under the pointer: point, face normal, nearest surface vertex. */
  hit(event) {
    if (!this.view.surface) return null;
    this.raycaster.setFromCamera(this.view.ndc(event), this.view.camera);
    const hits = this.raycaster.intersectObject(this.view.surface, false);
    if (hits.length === 0) return null;
    const { point, face } = hits[0];
    let best = -1, bestDistance = Infinity;
    for (const i of [face.a, face.b, face.c]) {
      const d = this.view.vertex(i).distanceToSquared(point);
      if (d < bestDistance) [best, bestDistance] = [i, d];
    }
    const normal = face.normal.clone();
    if (normal.dot(this.raycaster.ray.direction) > 0) normal.negate();
    return { point, normal, vertex: best };
  }

  down(event) {
    const tool = this.toolFor(event);
    if (!tool) return;
    const hit = this.hit(event);
    if (!hit) return;
    event.stopImmediatePropagation();
    event.preventDefault();
    this.view.orbit.enabled = false;
    this.view.canvas.setPointerCapture(event.pointerId);
    if (tool === 'pull') this.startPull(hit);
    else this.startPress(hit, event);
  }

  startPull(hit) {
    const anchor = this.view.vertex(hit.vertex);
    const facing = this.view.camera.getWorldDirection(new THREE.Vector3());
    this.drag = {
      tool: 'pull',
      vertex: hit.vertex,
      plane: new THREE.Plane().setFromNormalAndCoplanarPoint(facing, anchor),
      offset: anchor.clone().sub(hit.point),
      target: anchor.clone(),
    };
    this.picked = hit.vertex;
    this.send({ type: 'grab', vertex: this.vertexIds[hit.vertex], target: anchor.toArray() });
    this.view.showSpring(hit.vertex, this.drag.target);
  }

  startPress(hit, event) {
    const camera = this.view.camera;
    const right = new THREE.Vector3().setFromMatrixColumn(camera.matrixWorld, 0);
    this.drag = {
      tool: 'press',
      contact: hit.point.clone(),
      normal: hit.normal,
      along: right.addScaledVector(hit.normal, -right.dot(hit.normal)).normalize(),
      x0: event.clientX,
      y0: event.clientY,
      centre: null,
    };
    this.movePress(event);
  }

  move(event) {
    if (!this.drag) return;
    if (this.drag.tool === 'pull') this.movePull(event);
    else this.movePress(event);
  }

  movePull(event) {
    this.raycaster.setFromCamera(this.view.ndc(event), this.view.camera);
    const onPlane = new THREE.Vector3();
    if (!this.raycaster.ray.intersectPlane(this.drag.plane, onPlane)) return;
    this.drag.target.copy(onPlane.add(this.drag.offset));
    this.send({ type: 'drag', target: this.drag.target.toArray() });
  }

  movePress(event) {
    const d = this.drag, r = this.settings.radius;
    const depth = (r * (event.clientY - d.y0)) / PIXELS_PER_RADIUS;
    const slide = (r * (event.clientX - d.x0)) / PIXELS_PER_RADIUS;
    d.centre = d.contact.clone().addScaledVector(d.normal, r - depth).addScaledVector(d.along, slide);
    this.send({ type: 'press', center: d.centre.toArray(), radius: r });
    this.view.showIndenter(d.centre, r);
  }

  up(event) {
    if (!this.drag) return;
    this.drag = null;
    this.send({ type: 'release' });
    this.view.orbit.enabled = true;
    if (this.view.canvas.hasPointerCapture(event.pointerId)) this.view.canvas.releasePointerCapture(event.pointerId);
    this.view.showSpring(-1);
    this.view.showIndenter(null);
  }

  /** The server refused the tool (an error about grab, drag or press): stop drawing and sending it. */
  cancel() {
    if (!this.drag) return;
    this.drag = null;
    this.view.orbit.enabled = true;
    this.view.showSpring(-1);
    this.view.showIndenter(null);
  }

  /** Redraws the spring to the moving vertex; call once per frame. */
  refresh() {
    if (this.drag?.tool === 'pull') this.view.showSpring(this.drag.vertex, this.drag.target);
  }
}
