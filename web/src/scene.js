// The 3D view: the boundary surface, its edges, fixed vertices, active loads,
// the pull spring and the indenter, with an orbiting camera (z is up).

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

/** Clear colour of the canvas; the end-to-end test compares pixels against it. */
export const BACKGROUND = 0x1d2127;

const TOOL_COLOUR = 0xffb000;
const FIXED_COLOUR = 0x8a8f98;
const LOAD_COLOUR = 0xff4060;

/** Unique undirected edges of a triangle list, flat [i, j, ...]. */
export function edgesOfTriangles(triangles) {
  const seen = new Set();
  const out = [];
  for (let t = 0; t < triangles.length; t += 3) {
    for (let c = 0; c < 3; ++c) {
      const a = triangles[t + c], b = triangles[t + ((c + 1) % 3)];
      const key = a < b ? a * 4294967296 + b : b * 4294967296 + a;
      if (!seen.has(key)) {
        seen.add(key);
        out.push(a, b);
      }
    }
  }
  return out;
}

export class View {
  /** @param {HTMLElement} container element the canvas fills */
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setClearColor(BACKGROUND);
    container.appendChild(this.renderer.domElement);
    this.canvas = this.renderer.domElement;

    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 1.6));
    const key = new THREE.DirectionalLight(0xffffff, 1.8);
    key.position.set(0.4, -0.6, 1);
    this.camera.add(key);
    this.scene.add(this.camera);
    this.orbit = new OrbitControls(this.camera, this.canvas);
    this.orbit.enableDamping = true;

    this.object = new THREE.Group();
    this.scene.add(this.object);
    this.tools = this.makeTools();
    this.loads = new THREE.Group();
    this.scene.add(this.loads);
    this.surface = null;
    this.resize();
    window.addEventListener('resize', () => this.resize());
    this.renderer.setAnimationLoop(() => this.render());
  }

  makeTools() {
    const spring = new THREE.Line(
      new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]),
      new THREE.LineBasicMaterial({ color: TOOL_COLOUR }),
    );
    const target = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: TOOL_COLOUR }));
    const indenter = new THREE.Mesh(
      new THREE.SphereGeometry(1, 32, 24),
      new THREE.MeshStandardMaterial({ color: TOOL_COLOUR, transparent: true, opacity: 0.45, roughness: 0.4 }),
    );
    for (const part of [spring, target, indenter]) {
      part.visible = false;
      this.scene.add(part);
    }
    return { spring, target, indenter };
  }

  /** Builds the object from a scene message and points the camera at it. */
  setScene(scene) {
    for (const part of this.object.children) {
      part.geometry.dispose();
      part.material.dispose();
    }
    this.object.clear();
    const n = scene.surface_vertices.length;
    const geometry = new THREE.BufferGeometry();
    this.position = new THREE.BufferAttribute(Float32Array.from(scene.positions), 3).setUsage(THREE.DynamicDrawUsage);
    this.colour = new THREE.BufferAttribute(new Float32Array(3 * n).fill(0.6), 3).setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute('position', this.position);
    geometry.setAttribute('color', this.colour);
    geometry.setIndex(scene.triangles);
    geometry.computeBoundingSphere();
    const material = new THREE.MeshStandardMaterial({
      vertexColors: true, flatShading: true, roughness: 0.75, metalness: 0, side: THREE.DoubleSide,
      polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,
    });
    this.surface = new THREE.Mesh(geometry, material);
    this.edges = this.indexed(THREE.LineSegments, scene.edges ?? edgesOfTriangles(scene.triangles),
      new THREE.LineBasicMaterial({ color: 0x000000, transparent: true, opacity: 0.35 }));
    this.fixed = this.indexed(THREE.Points, scene.fixed ?? [],
      new THREE.PointsMaterial({ color: FIXED_COLOUR, size: 5, sizeAttenuation: false }));
    this.object.add(this.surface, this.edges, this.fixed);
    this.sceneLoads = scene.loads ?? [];
    this.fit(scene.rest_positions);
    this.makeLoads();
  }

  /** A drawable of `Kind` over the shared positions, drawing the listed surface vertices. */
  indexed(Kind, index, material) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', this.position);
    geometry.setIndex(index);
    const part = new Kind(geometry, material);
    part.frustumCulled = false;
    return part;
  }

  fit(rest) {
    const box = new THREE.Box3().setFromArray(rest);
    const centre = box.getCenter(new THREE.Vector3());
    this.size = Math.max(box.getSize(new THREE.Vector3()).length(), 1e-6);
    this.camera.near = this.size / 200;
    this.camera.far = this.size * 50;
    this.camera.position.copy(centre).add(new THREE.Vector3(0.75, -1.35, 0.9).multiplyScalar(this.size));
    this.camera.updateProjectionMatrix();
    this.orbit.target.copy(centre);
    this.orbit.update();
    this.tools.target.scale.setScalar(this.size / 150);
  }

  /** Shows a frame: positions [3 n_s] and colours [3 n_s] (0..1); draws loads active at `time`. */
  update(positions, colours, time) {
    if (!this.surface) return;
    this.position.array.set(positions);
    this.position.needsUpdate = true;
    this.colour.array.set(colours);
    this.colour.needsUpdate = true;
    this.surface.geometry.computeBoundingSphere();
    this.drawLoads(time);
  }

  /** One arrow per load with a force and surface vertices, hidden until drawLoads shows it. */
  makeLoads() {
    for (const arrow of this.loads.children) arrow.dispose();
    this.loads.clear();
    const length = this.size / 5;
    for (const load of this.sceneLoads) {
      const dir = new THREE.Vector3(...load.force);
      const arrow = new THREE.ArrowHelper(dir.normalize(), new THREE.Vector3(), length, LOAD_COLOUR, length / 4, length / 8);
      arrow.visible = false;
      arrow.userData = { load, dir, length, usable: load.vertices.length > 0 && dir.lengthSq() > 0 };
      this.loads.add(arrow);
    }
  }

  /** Shows the loads active at `time`, each arrow ending at the centre of its vertices. */
  drawLoads(time) {
    const x = this.position.array, centre = new THREE.Vector3(), p = new THREE.Vector3();
    for (const arrow of this.loads.children) {
      const { load, dir, length, usable } = arrow.userData;
      arrow.visible = usable && load.start <= time && time < load.end;
      if (!arrow.visible) continue;
      centre.set(0, 0, 0);
      for (const i of load.vertices) centre.add(p.fromArray(x, 3 * i));
      centre.divideScalar(load.vertices.length);
      arrow.position.copy(centre).addScaledVector(dir, -length);
    }
  }

  /** Position of surface vertex i as a Vector3. */
  vertex(i, out = new THREE.Vector3()) {
    return out.fromArray(this.position.array, 3 * i);
  }

  /** Draws the pull spring from surface vertex i to `target`, or hides it (i < 0). */
  showSpring(i, target) {
    const { spring, target: marker } = this.tools;
    spring.visible = marker.visible = i >= 0;
    if (i < 0) return;
    const ends = spring.geometry.attributes.position;
    ends.setXYZ(0, ...this.vertex(i).toArray());
    ends.setXYZ(1, target.x, target.y, target.z);
    ends.needsUpdate = true;
    marker.position.copy(target);
  }

  /** Shows the indenter at `centre` with `radius`, or hides it (centre null). */
  showIndenter(centre, radius) {
    const sphere = this.tools.indenter;
    sphere.visible = centre !== null;
    if (centre) {
      sphere.position.copy(centre);
      sphere.scale.setScalar(radius);
    }
  }

  setEdgesVisible(on) {
    if (this.edges) this.edges.visible = on;
  }

  /** CSS pixel position (relative to the page) of surface vertex i. */
  project(i) {
    const p = this.vertex(i).project(this.camera);
    const rect = this.canvas.getBoundingClientRect();
    return { x: rect.left + (0.5 + 0.5 * p.x) * rect.width, y: rect.top + (0.5 - 0.5 * p.y) * rect.height };
  }

  /** Normalized device coordinates of a pointer event. */
  ndc(event) {
    const rect = this.canvas.getBoundingClientRect();
    return new THREE.Vector2(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
  }

  resize() {
    const w = this.container.clientWidth, h = Math.max(this.container.clientHeight, 1);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  render() {
    this.orbit.update();
    this.renderer.render(this.scene, this.camera);
  }
}
