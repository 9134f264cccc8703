// The 3D viewer: markers (coloured by the segment they sit on, unlabelled in grey), the skeleton's
// segments, the cameras as frustums, the capture volume as a box and the floor grid, every frame
// of the take; play, pause, scrub, speed, orbit and zoom (three's OrbitControls); a click on a
// marker selects it.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { colour, element } from './data.js';

export const BACKGROUND = 0x1d2026;
const BACKGROUND_RGB = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255];  // sRGB

function isBackground(pixels, i) {
  return Math.abs(pixels[i] - BACKGROUND_RGB[0]) + Math.abs(pixels[i + 1] - BACKGROUND_RGB[1]) +
    Math.abs(pixels[i + 2] - BACKGROUND_RGB[2]) <= 24;
}
const UNLABELLED = /^(\*.*|[UMP]\d+|)$/;  // Hamilton's U001/M001, a C3D's P1 or *12, or no label

function markerColour(label, segment) {
  if (segment >= 0) return new THREE.Color(colour(segment, 75, 60));
  return new THREE.Color(UNLABELLED.test(label) ? 0x8a8a8a : 0x7fc8ff);
}

// The finite points of `values` (xyz triples, `perFrame` a frame) of at most ~400 frames.
function samplePoints(values, perFrame, frames, out = []) {
  if (perFrame === 0 || frames === 0) return out;
  const step = Math.max(1, Math.floor(frames / 400));
  for (let f = 0; f < frames; f += step) {
    for (let i = 0; i < perFrame; ++i) {
      const k = (f * perFrame + i) * 3;
      if (Number.isFinite(values[k])) out.push(new THREE.Vector3(values[k], values[k + 1], values[k + 2]));
    }
  }
  return out;
}

// A box around most of `points`: their median +- the 95th percentile of the distances to it per
// axis, so that a few far points (a C3D's virtual points, ghosts) do not shrink the subject.
function robustBox(points) {
  const box = new THREE.Box3();
  if (!points.length) return box;
  const median = (a) => a.sort((x, y) => x - y)[Math.floor(a.length / 2)];
  const centre = new THREE.Vector3(median(points.map((p) => p.x)), median(points.map((p) => p.y)), median(points.map((p) => p.z)));
  const reach = ['x', 'y', 'z'].map((axis) => {
    const d = points.map((p) => Math.abs(p[axis] - centre[axis])).sort((x, y) => x - y);
    return d[Math.floor(0.95 * (d.length - 1))];
  });
  return box.setFromCenterAndSize(centre, new THREE.Vector3(...reach).multiplyScalar(2));
}

function floorGrid(box) {
  const extent = box.isEmpty() ? 4 : Math.max(Math.abs(box.min.x), Math.abs(box.max.x), Math.abs(box.min.y), Math.abs(box.max.y));
  const size = Math.max(4, 2 * Math.ceil(extent * 1.1));
  const grid = new THREE.GridHelper(size, size * 2, 0x5a6270, 0x353b45);
  grid.rotation.x = Math.PI / 2;  // three's grid lies in XZ; the world is Z up
  return grid;
}

function cameraFrustums(cameras) {
  const points = [];
  for (const c of cameras) {
    const [a, b, d, e] = c.corners;
    for (const corner of c.corners) points.push(...c.center, ...corner);
    points.push(...a, ...b, ...b, ...d, ...d, ...e, ...e, ...a);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0xf0d060 }));
}

// The capture volume (seen by enough cameras) as a wire box; null when the scene has none.
function captureVolumeBox(volumeBox) {
  if (!volumeBox || volumeBox.length !== 6) return null;
  const box = new THREE.Box3(new THREE.Vector3(...volumeBox.slice(0, 3)), new THREE.Vector3(...volumeBox.slice(3)));
  return new THREE.Box3Helper(box, 0x4fa3d8);
}

class Viewer {
  // Builds the page part and the three.js scene and starts compiling its shaders (in the GPU
  // process, while the caller decodes the tracks); setTracks() then fills in the motion.
  constructor(container, scene) {
    this.scene = scene;
    this.frames = Math.max(1, scene.num_frames);
    this.rate = scene.rate_hz > 0 ? scene.rate_hz : 100;
    // A long take's scene holds every frame_step-th frame of the take (report/scene.h): scene
    // frame f is take frame f * step, at time f / rate.
    this.step = scene.frame_step || 1;
    this.labels = scene.marker_labels;
    this.M = this.labels.length;
    this.S = scene.segment_names.length;
    this.frame = 0;
    this.playing = false;
    this.speed = 1;
    this.selected = -1;
    this.buildDom(container);
    this.buildThree();
  }

  // `tracks`: { markers, segments }, each a Tracks (tracks.js) whose first chunk is decoded; the
  // view frames what that chunk shows.
  setTracks(tracks) {
    this.tracks = tracks;
    this.positions = tracks.markers.positions;
    this.residuals = tracks.markers.residuals;
    this.segmentPositions = tracks.segments.positions;
    this.segmentFrames = tracks.segments.frames;
    const decoded = (t) => Math.min(t.frames, t.spec.chunk_frames);
    const points = samplePoints(this.positions, this.M, decoded(tracks.markers));
    samplePoints(this.segmentPositions, this.S, decoded(tracks.segments), points);
    const subject = robustBox(points);
    const all = new THREE.Box3().setFromPoints(points);
    for (const c of this.scene.cameras) all.expandByPoint(new THREE.Vector3(...c.center));
    this.world.remove(this.grid);
    this.grid = floorGrid(all);
    this.world.add(this.grid);
    this.subjectBox = subject;
    this.allBox = all;
    this.frameView(subject);
    this.setFrame(0);
    this.last = performance.now();
    this.renderer.setAnimationLoop((now) => this.tick(now));
  }

  buildDom(container) {
    this.box = element('div', { class: 'canvas-box' });
    this.overlay = element('div', { class: 'overlay' });
    this.info = element('div', { class: 'marker-info', text: this.M ? 'Click a marker to see its label, trajectory and residual.' : '' });
    this.play = element('button', { type: 'button', text: 'Play' });
    this.slider = element('input', { type: 'range', min: 0, max: this.frames - 1, value: 0, step: 1 });
    this.speedSelect = element('select', {}, ...[0.1, 0.25, 0.5, 1, 2, 4].map((s) => element('option', { value: s, text: `${s}x` })));
    this.speedSelect.value = '1';
    this.readout = element('span', { class: 'readout' });
    this.showLabels = element('input', { type: 'checkbox' });
    this.showLabels.checked = this.M > 0 && this.M <= 60;
    const fitSubject = element('button', { type: 'button', text: 'Fit subject' });
    const fitAll = element('button', { type: 'button', text: 'Fit all' });
    fitSubject.addEventListener('click', () => this.frameView(this.subjectBox));
    fitAll.addEventListener('click', () => this.frameView(this.allBox));
    const bar = element('div', { class: 'controls' }, this.play, this.slider, this.speedSelect, this.readout,
      element('label', {}, this.showLabels, 'labels'), fitSubject, fitAll);
    container.append(element('div', { class: 'viewer' }, this.box, bar, this.info));
    this.box.append(this.overlay);
    this.play.addEventListener('click', () => this.toggle());
    this.slider.addEventListener('input', () => { this.playing = false; this.play.textContent = 'Play'; this.setFrame(+this.slider.value); });
    this.speedSelect.addEventListener('change', () => { this.speed = +this.speedSelect.value; });
    this.showLabels.addEventListener('change', () => this.setFrame(this.frame));
    this.labelNodes = this.labels.map((label) => {
      const node = element('span', { class: 'label', text: label });
      this.overlay.append(node);
      return node;
    });
  }

  buildThree() {
    const width = this.box.clientWidth || 960;
    const height = this.box.clientHeight || 540;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    // No shader status queries (they wait for the GPU process): the shaders then compile there
    // while this thread goes on; three's own shaders, and the test checks what is drawn.
    this.renderer.debug.checkShaderErrors = false;
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(width, height);
    this.box.prepend(this.renderer.domElement);
    this.world = new THREE.Scene();
    this.world.background = new THREE.Color(BACKGROUND);
    this.world.add(new THREE.HemisphereLight(0xffffff, 0x404040, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.2);
    sun.position.set(3, -4, 8);
    this.world.add(sun);
    this.camera = new THREE.PerspectiveCamera(45, width / height, 0.01, 2000);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.grid = floorGrid(new THREE.Box3());  // replaced in setTracks; compiles its shader now
    this.world.add(this.grid);
    if (this.scene.cameras.length) {
      this.frustums = cameraFrustums(this.scene.cameras);
      this.world.add(this.frustums);
    }
    this.volume = captureVolumeBox(this.scene.volume_box);
    if (this.volume) this.world.add(this.volume);
    this.addMarkers();
    this.addSkeleton();
    this.addTrajectory();
    this.renderer.domElement.addEventListener('pointerdown', (e) => { this.down = [e.clientX, e.clientY]; });
    this.renderer.domElement.addEventListener('pointerup', (e) => this.click(e));
    new ResizeObserver(() => this.resize()).observe(this.box);
    this.renderer.compile(this.world, this.camera);  // starts the GPU process on the shaders
    this.renderer.getContext().flush();
  }

  // Looks at `box` from the front right, above, from far enough to see all of it.
  frameView(box) {
    const target = box.isEmpty() ? new THREE.Vector3(0, 0, 1) : box.getCenter(new THREE.Vector3());
    const size = Math.max(1.5, box.isEmpty() ? 3 : box.getSize(new THREE.Vector3()).length());
    const distance = (0.6 * size) / Math.tan((this.camera.fov * Math.PI) / 360);
    this.camera.position.copy(target).add(new THREE.Vector3(0.55, -0.75, 0.38).normalize().multiplyScalar(distance));
    this.camera.near = distance / 500;
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(target);
    this.controls.update();
  }

  addMarkers() {
    const geometry = new THREE.SphereGeometry(0.012, 14, 10);
    this.markers = new THREE.InstancedMesh(geometry, new THREE.MeshLambertMaterial(), Math.max(1, this.M));
    this.markers.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    this.markerColours = this.labels.map((l, m) => markerColour(l, this.scene.marker_segments[m] ?? -1));
    for (let m = 0; m < this.M; ++m) this.markers.setColorAt(m, this.markerColours[m]);
    this.markers.count = this.M;
    this.markers.frustumCulled = false;
    this.world.add(this.markers);
  }

  addSkeleton() {
    this.bones = [];
    for (let s = 0; s < this.S; ++s) if (this.scene.segment_parents[s] >= 0) this.bones.push(s);
    const geometry = new THREE.BufferGeometry();
    this.bonePositions = new Float32Array(this.bones.length * 6);
    const colours = new Float32Array(this.bones.length * 6);
    this.bones.forEach((s, i) => {
      const c = new THREE.Color(colour(s, 60, 70));
      colours.set([c.r, c.g, c.b, c.r, c.g, c.b], i * 6);
    });
    geometry.setAttribute('position', new THREE.BufferAttribute(this.bonePositions, 3).setUsage(THREE.DynamicDrawUsage));
    geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    this.skeleton = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.skeleton.frustumCulled = false;
    this.world.add(this.skeleton);
    const joints = new THREE.InstancedMesh(new THREE.SphereGeometry(0.01, 10, 8), new THREE.MeshLambertMaterial({ color: 0xdddddd }), Math.max(1, this.S));
    joints.count = this.S;
    joints.frustumCulled = false;
    this.joints = joints;
    this.world.add(joints);
  }

  addTrajectory() {
    this.trajectory = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xffffff, transparent: true, opacity: 0.7 }));
    this.trajectory.frustumCulled = false;
    this.world.add(this.trajectory);
  }

  // The take's frame number of scene frame f.
  takeFrame(f) {
    return f * this.step;
  }

  markerAt(f, m, out) {
    const k = (f * this.M + m) * 3;
    return out.set(this.positions[k], this.positions[k + 1], this.positions[k + 2]);
  }

  segmentAt(f, s, out) {
    const k = (Math.min(f, this.segmentFrames - 1) * this.S + s) * 3;
    return out.set(this.segmentPositions[k], this.segmentPositions[k + 1], this.segmentPositions[k + 2]);
  }

  setFrame(f) {
    this.frame = Math.max(0, Math.min(this.frames - 1, Math.round(f)));
    this.tracks.markers.ensure(this.frame);
    this.tracks.segments.ensure(Math.min(this.frame, this.segmentFrames - 1));
    const p = new THREE.Vector3();
    const matrix = new THREE.Matrix4();
    const hidden = new THREE.Matrix4().makeScale(0, 0, 0);
    for (let m = 0; m < this.M; ++m) {
      const valid = this.frame < this.scene.num_frames && Number.isFinite(this.markerAt(this.frame, m, p).x);
      this.markers.setMatrixAt(m, valid ? matrix.makeTranslation(p.x, p.y, p.z) : hidden);
    }
    this.markers.instanceMatrix.needsUpdate = true;
    this.updateSkeleton();
    this.slider.value = this.frame;
    this.readout.textContent = `frame ${this.takeFrame(this.frame)} / ${this.takeFrame(this.frames - 1)}, ${(this.frame / this.rate).toFixed(3)} s`;
    this.updateSelection();
  }

  updateSkeleton() {
    if (!this.segmentFrames) return;
    const a = new THREE.Vector3();
    const b = new THREE.Vector3();
    const matrix = new THREE.Matrix4();
    const hidden = new THREE.Matrix4().makeScale(0, 0, 0);
    this.bones.forEach((s, i) => {
      this.segmentAt(this.frame, s, b);
      this.segmentAt(this.frame, this.scene.segment_parents[s], a);
      if (!Number.isFinite(a.x) || !Number.isFinite(b.x)) a.set(0, 0, 0), b.set(0, 0, 0);
      this.bonePositions.set([a.x, a.y, a.z, b.x, b.y, b.z], i * 6);
    });
    this.skeleton.geometry.attributes.position.needsUpdate = true;
    for (let s = 0; s < this.S; ++s) {
      this.segmentAt(this.frame, s, a);
      this.joints.setMatrixAt(s, Number.isFinite(a.x) ? matrix.makeTranslation(a.x, a.y, a.z) : hidden);
    }
    this.joints.instanceMatrix.needsUpdate = true;
  }

  updateLabels() {
    const width = this.box.clientWidth;
    const height = this.box.clientHeight;
    const p = new THREE.Vector3();
    for (let m = 0; m < this.M; ++m) {
      const node = this.labelNodes[m];
      const show = (this.showLabels.checked || m === this.selected) && this.frame < this.scene.num_frames;
      if (!show || !Number.isFinite(this.markerAt(this.frame, m, p).x)) { node.style.display = 'none'; continue; }
      p.project(this.camera);
      if (p.z > 1) { node.style.display = 'none'; continue; }
      node.style.display = 'block';
      node.style.transform = `translate(${((p.x + 1) / 2) * width + 6}px, ${((1 - p.y) / 2) * height - 8}px)`;
      node.classList.toggle('selected', m === this.selected);
    }
  }

  click(e) {
    if (!this.down || Math.hypot(e.clientX - this.down[0], e.clientY - this.down[1]) > 4) return;
    const rect = this.renderer.domElement.getBoundingClientRect();
    const pointer = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(pointer, this.camera);
    const hit = ray.intersectObject(this.markers)[0];
    this.select(hit ? hit.instanceId : -1);
  }

  // Selects marker m (-1: none): its trajectory over the whole take and its residual.
  select(m) {
    this.selected = m;
    if (m >= 0) this.tracks.markers.ensureAll();
    const points = [];
    if (m >= 0) {
      const step = Math.max(1, Math.floor(this.scene.num_frames / 20000));
      const a = new THREE.Vector3();
      const b = new THREE.Vector3();
      for (let f = step; f < this.scene.num_frames; f += step) {
        this.markerAt(f - step, m, a);
        this.markerAt(f, m, b);
        if (Number.isFinite(a.x) && Number.isFinite(b.x)) points.push(a.x, a.y, a.z, b.x, b.y, b.z);
      }
    }
    this.trajectory.geometry.dispose();
    this.trajectory.geometry = new THREE.BufferGeometry();
    this.trajectory.geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
    if (this.onSelect) this.onSelect(m);
    if (m < 0) this.info.textContent = this.M ? 'Click a marker to see its label, trajectory and residual.' : '';
    this.updateSelection();
  }

  updateSelection() {
    const m = this.selected;
    if (m < 0) return;
    const r = this.residuals[this.frame * this.M + m];
    const p = this.markerAt(Math.min(this.frame, this.scene.num_frames - 1), m, new THREE.Vector3());
    const state = r === undefined || r < 0 ? 'missing' : r === 0 ? 'filled' : `residual ${r.toFixed(3)} mm`;
    const where = Number.isFinite(p.x) ? `(${p.x.toFixed(3)}, ${p.y.toFixed(3)}, ${p.z.toFixed(3)}) m` : '';
    this.info.textContent = `${this.labels[m]}: frame ${this.takeFrame(this.frame)}, ${state} ${where}`;
  }

  toggle() {
    this.playing = !this.playing;
    this.play.textContent = this.playing ? 'Pause' : 'Play';
  }

  resize() {
    const width = this.box.clientWidth;
    const height = this.box.clientHeight;
    if (!width || !height) return;
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(width, height);
  }

  tick(now) {
    const dt = Math.min(0.25, (now - this.last) / 1000);
    this.last = now;
    if (this.playing) {
      this.position = (this.position ?? this.frame) + dt * this.rate * this.speed;
      if (this.position >= this.frames) this.position = 0;
      if (Math.floor(this.position) !== this.frame) this.setFrame(Math.floor(this.position));
    } else {
      this.position = this.frame;
    }
    this.controls.update();
    this.renderer.render(this.world, this.camera);
    this.updateLabels();
  }

  // For tests: renders now and counts the pixels that differ from the background.
  drawnPixels() {
    this.renderer.render(this.world, this.camera);
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const pixels = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let drawn = 0;
    for (let i = 0; i < pixels.length; i += 4) if (!isBackground(pixels, i)) ++drawn;
    return { drawn, total: w * h };
  }

  // For tests: the markers present at this frame whose projected centre pixel is drawn (not
  // background), rendered with the skeleton, floor and cameras hidden so that only markers count.
  probeMarkers() {
    const others = [this.skeleton, this.joints, this.grid, this.frustums, this.volume, this.trajectory].filter(Boolean);
    for (const o of others) o.visible = false;
    this.renderer.render(this.world, this.camera);
    for (const o of others) o.visible = true;
    const gl = this.renderer.getContext();
    const w = gl.drawingBufferWidth;
    const h = gl.drawingBufferHeight;
    const p = new THREE.Vector3();
    let visible = 0;
    let hits = 0;
    const pixel = new Uint8Array(4);
    for (let m = 0; m < this.M; ++m) {
      if (!Number.isFinite(this.markerAt(this.frame, m, p).x)) continue;
      p.project(this.camera);
      if (Math.abs(p.x) > 0.98 || Math.abs(p.y) > 0.98 || p.z > 1) continue;
      ++visible;
      gl.readPixels(Math.floor(((p.x + 1) / 2) * w), Math.floor(((p.y + 1) / 2) * h), 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      if (!isBackground(pixel, 0)) ++hits;
    }
    return { visible, hits };
  }
}

export function createViewer(container, scene) {
  return new Viewer(container, scene);
}
