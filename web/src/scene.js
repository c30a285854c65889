// The 3D cell: the run's own cell.xml loaded by MuJoCo's WebAssembly build, posed per frame from
// qpos.csv by MuJoCo's forward kinematics, each visible geom drawn by three.js. The cube's
// stickers and its turning layer come from cube.csv, as the simulator sets them (see
// src/sim/cube_mechanism.cpp: it repaints the stickers at each locked quarter and moves the
// turning layer's visual geoms onto its rotor, which qpos does not say).
import loadMujoco from '@mujoco/mujoco';
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { RunError, indexAt } from './data.js';

const FACES = 'URFDLB';
// Visual geom groups: collision-only geoms (group 3, transparent) are not drawn.
const HIDDEN_GROUP = 3;

function geometryFor(mj, model, g) {
  const s = model.geom_size.slice(3 * g, 3 * g + 3);
  const type = model.geom_type[g];
  const T = mj.mjtGeom;
  if (type === T.mjGEOM_BOX.value) return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
  if (type === T.mjGEOM_SPHERE.value) return new THREE.SphereGeometry(s[0], 20, 14);
  if (type === T.mjGEOM_ELLIPSOID.value) {
    const geo = new THREE.SphereGeometry(1, 20, 14);
    geo.scale(s[0], s[1], s[2]);
    return geo;
  }
  // MuJoCo's capsules and cylinders lie along their z axis, three.js's along y.
  if (type === T.mjGEOM_CAPSULE.value)
    return new THREE.CapsuleGeometry(s[0], 2 * s[1], 6, 16).rotateX(Math.PI / 2);
  if (type === T.mjGEOM_CYLINDER.value)
    return new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 20).rotateX(Math.PI / 2);
  if (type === T.mjGEOM_PLANE.value)
    return new THREE.PlaneGeometry(2 * (s[0] || 2), 2 * (s[1] || 2));
  if (type === T.mjGEOM_MESH.value) {
    const id = model.geom_dataid[g];
    const v0 = model.mesh_vertadr[id];
    const nv = model.mesh_vertnum[id];
    const f0 = model.mesh_faceadr[id];
    const nf = model.mesh_facenum[id];
    const geo = new THREE.BufferGeometry();
    geo.setAttribute('position', new THREE.BufferAttribute(Float32Array.from(model.mesh_vert.slice(3 * v0, 3 * (v0 + nv))), 3));
    geo.setIndex(Array.from(model.mesh_face.slice(3 * f0, 3 * (f0 + nf))));
    geo.computeVertexNormals();
    return geo;
  }
  return null;
}

export class CellScene {
  static async create(container, xml, qpos, cube) {
    const mj = await loadMujoco();
    let model;
    try {
      model = mj.MjModel.from_xml_string(xml);
    } catch (e) {
      throw new RunError(`MuJoCo cannot load cell.xml: ${e.message || e}`);
    }
    return new CellScene(mj, model, container, qpos, cube);
  }

  constructor(mj, model, container, qpos, cube) {
    this.mj = mj;
    this.model = model;
    this.data = new mj.MjData(model);
    this.qpos = qpos;
    this.cube = cube;
    const nq = model.nq;
    if (qpos.names.length - 1 !== nq)
      throw new RunError(`qpos.csv has ${qpos.names.length - 1} joint columns, cell.xml's model has nq = ${nq}`);
    this.times = qpos.column('t_s');
    this.cubeTimes = cube.column('t_s');
    this.name = (type, id) => mj.mj_id2name(model, type, id) || '';

    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);
    const frame = document.createElement('div');
    frame.className = 'inset-frame';
    frame.innerHTML = '<span>cube</span>';
    container.appendChild(frame);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xeef1f5);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
    this.camera.up.set(0, 0, 1);
    // Both arms and the cube large enough to read its faces: from the front, a little above.
    this.camera.position.set(0.35, -1.55, 1.65);
    // A close-up of the cube in the corner, following it: its stickers at a readable size.
    this.closeUp = new THREE.PerspectiveCamera(30, 4 / 3, 0.01, 10);
    this.closeUp.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 1.12);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, -2, 4);
    this.scene.add(sun);

    this.buildGeoms();
    new ResizeObserver(() => this.resize(container)).observe(container);
    this.resize(container);
  }

  buildGeoms() {
    const { mj, model } = this;
    const OBJ = mj.mjtObj;
    this.meshes = [];
    this.stickers = []; // [geom, facelet index]
    this.skinGeoms = []; // the cube's visual geoms with their position in the skin body
    const skin = mj.mj_name2id(model, OBJ.mjOBJ_BODY.value, 'cube_skin');
    this.rotors = FACES.split('').map((f) => mj.mj_name2id(model, OBJ.mjOBJ_BODY.value, `cube_${f}`));
    this.skin = skin;
    for (let g = 0; g < model.ngeom; ++g) {
      const rgba = model.geom_rgba.slice(4 * g, 4 * g + 4);
      if (model.geom_group[g] === HIDDEN_GROUP || rgba[3] === 0) continue;
      const geo = geometryFor(mj, model, g);
      if (!geo) continue;
      const mat = new THREE.MeshStandardMaterial({
        color: new THREE.Color(rgba[0], rgba[1], rgba[2]), roughness: 0.6, metalness: 0.1,
        transparent: rgba[3] < 1, opacity: rgba[3],
      });
      const mesh = new THREE.Mesh(geo, mat);
      mesh.matrixAutoUpdate = false;
      mesh.userData.geom = g;
      this.scene.add(mesh);
      this.meshes.push(mesh);
      const name = this.name(OBJ.mjOBJ_GEOM.value, g);
      const sticker = /^sticker(\d+)$/.exec(name);
      if (sticker) this.stickers.push([mesh, Number(sticker[1])]);
      if (skin >= 0 && model.geom_bodyid[g] === skin) {
        this.skinGeoms.push({ g, pos: Array.from(model.geom_pos.slice(3 * g, 3 * g + 3)) });
      }
    }
    // Each face's colour: the generator paints the solved cube, so a centre sticker shows it.
    this.faceColour = {};
    for (const [mesh, i] of this.stickers)
      if (i % 9 === 4) this.faceColour[FACES[i / 9 | 0]] = mesh.material.color.clone();
    // A layer's geoms: its cubies and their stickers lie beyond half a cubie pitch along its axis.
    const pitch = Math.max(...this.skinGeoms.map((s) => Math.abs(s.pos[0])));
    this.layerOf = FACES.split('').map((f, k) => {
      const j = mj.mj_name2id(model, OBJ.mjOBJ_JOINT.value, `cube_${f}_hinge`);
      const axis = j >= 0 ? Array.from(model.jnt_axis.slice(3 * j, 3 * j + 3)) : null;
      if (!axis || this.rotors[k] < 0) return [];
      return this.skinGeoms
        .filter((s) => s.pos[0] * axis[0] + s.pos[1] * axis[1] + s.pos[2] * axis[2] > pitch / 2)
        .map((s) => s.g);
    });
  }

  // Where MuJoCo's forward kinematics puts a body at the current frame (world, m).
  bodyPosition(name) {
    const b = this.mj.mj_name2id(this.model, this.mj.mjtObj.mjOBJ_BODY.value, name);
    return b < 0 ? null : Array.from(this.data.xpos.subarray(3 * b, 3 * b + 3));
  }

  get bodyCount() {
    return this.model.nbody;
  }

  resize(container) {
    const w = container.clientWidth || 640;
    const h = container.clientHeight || 480;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // Poses everything at sim time t: the last recorded frame at or before it.
  setTime(t) {
    const { mj, model, data } = this;
    const row = indexAt(this.times, t);
    const qpos = data.qpos;
    for (let k = 0; k < model.nq; ++k) qpos[k] = this.qpos.columns[k + 1][row];
    const c = indexAt(this.cubeTimes, t);
    const turning = this.cube.column('turning_face')[c];
    const facelets = this.cube.column('facelets')[c];
    // The turning layer's geoms ride its rotor, the others the cube's skin (as in the sim).
    for (const s of this.skinGeoms) model.geom_bodyid[s.g] = this.skin;
    const face = FACES.indexOf(turning);
    if (face >= 0) for (const g of this.layerOf[face]) model.geom_bodyid[g] = this.rotors[face];
    mj.mj_kinematics(model, data);
    const xpos = data.geom_xpos;
    const xmat = data.geom_xmat;
    const m = new THREE.Matrix4();
    for (const mesh of this.meshes) {
      const g = mesh.userData.geom;
      const r = xmat.subarray(9 * g, 9 * g + 9);
      m.set(r[0], r[1], r[2], xpos[3 * g], r[3], r[4], r[5], xpos[3 * g + 1], r[6], r[7], r[8], xpos[3 * g + 2], 0, 0, 0, 1);
      mesh.matrix.copy(m);
    }
    if (facelets)
      for (const [mesh, i] of this.stickers) {
        const colour = this.faceColour[facelets[i]];
        if (colour) mesh.material.color.copy(colour);
      }
    const cube = mj.mj_name2id(model, mj.mjtObj.mjOBJ_BODY.value, 'cube');
    if (cube >= 0) {
      const p = data.xpos.subarray(3 * cube, 3 * cube + 3);
      this.closeUp.position.set(p[0] + 0.12, p[1] - 0.32, p[2] + 0.16);
      this.closeUp.lookAt(p[0], p[1], p[2]);
    }
    this.frame = { row, t: this.times[row], turning, facelets };
    this.render();
  }

  render() {
    const r = this.renderer;
    const size = r.getSize(new THREE.Vector2());
    r.setScissorTest(false);
    r.setViewport(0, 0, size.x, size.y);
    r.render(this.scene, this.camera);
    const w = Math.round(size.x * 0.3);
    const h = Math.round((w * 3) / 4);
    r.setScissorTest(true);
    r.setScissor(size.x - w - 6, 6, w, h);
    r.setViewport(size.x - w - 6, 6, w, h);
    r.render(this.scene, this.closeUp);
    r.setScissorTest(false);
  }
}
