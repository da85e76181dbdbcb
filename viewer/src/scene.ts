// The 3-D view: ground, body path, and the robot (body, wheels if it has them, legs, feet) with
// one workspace per leg, target landing points and instantaneous foot trajectories in the body
// frame. World and body frames are z-up as in algorithm.md §1.1.

import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import { legColor, PHASE_COLORS, phaseColor } from "./colors";
import type { Frame } from "./data";
import { footTrajectory, legForwardKinematics, legInverseKinematics, sectorOutline } from "./geometry";
import type { Vec3 } from "./geometry";
import type { RobotInfo } from "./robot";

const MAX_TRAJ_POINTS = 1300;
const MAX_PATH_POINTS = 200000;
// The first camera frames a robot that reaches this far from the body origin (hip to the far edge
// of its sector: Chariot III 1.10 m); a larger robot moves it back in proportion [m].
const FRAMED_RADIUS = 1.2;

// What the scene shows, by kind (the names of its objects), for tests and scripts.
export interface SceneContents {
  legs: string[]; // leg names with a drawn leg (hip offset, thigh, shank)
  feet: string[]; // leg names with a foot
  sectors: string[]; // leg names with a workspace outline on the ground
  wheels: [number, number][]; // centre of each wheel, body frame (x, y) [m]
  feetInView: string[]; // leg names whose foot lies inside the camera's picture
}

interface LegView {
  segments: THREE.Mesh[]; // hip offset, thigh, shank
  foot: THREE.Mesh;
  sectorFill: THREE.Mesh;
  target: THREE.Mesh;
  trajectory: THREE.Line;
  trajectoryPositions: Float32Array;
}

export class RobotScene {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera: THREE.PerspectiveCamera;
  private readonly controls: OrbitControls;
  private readonly robotGroup = new THREE.Group();
  private readonly legs: LegView[] = [];
  private readonly wheels: THREE.Mesh[] = [];
  private readonly pathPositions = new Float32Array(MAX_PATH_POINTS * 3);
  private readonly pathGeometry = new THREE.BufferGeometry();
  private readonly travelled: THREE.Line;
  private pathCount = 0;
  private readonly lastRobotPosition = new THREE.Vector3();
  private readonly phaseMaterials = PHASE_COLORS.map(
    (c) => new THREE.MeshLambertMaterial({ color: c }),
  );
  follow = true;
  private dirty = true; // something changed since the last render
  readonly software: boolean; // WebGL runs on a CPU rasteriser (SwiftShader, llvmpipe)

  constructor(
    private readonly container: HTMLElement,
    private readonly robot: RobotInfo,
  ) {
    THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
    this.software = softwareRenderer();
    // multisampling halves the frame rate of a software rasteriser; ?aa=1 or ?aa=0 overrides
    const aa = new URLSearchParams(location.search).get("aa");
    const antialias = aa === null ? !this.software : aa !== "0";
    this.renderer = new THREE.WebGLRenderer({ antialias, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setClearColor(0xf4f6f8);
    container.appendChild(this.renderer.domElement);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.05, 500);
    this.camera.up.set(0, 0, 1);
    const reach = Math.max(...robot.legs.map((l) => Math.hypot(l.base[0], l.base[1]) + l.outer_radius));
    const fit = Math.max(1, reach / FRAMED_RADIUS);
    this.camera.position.set(-1.5 * fit, -1.7 * fit, 1.2 * fit);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(0, 0, 0.2);
    this.controls.update();
    this.controls.addEventListener("change", () => {
      this.dirty = true;
    });

    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -2, 6);
    this.scene.add(sun);

    const grid = new THREE.GridHelper(200, 200, 0x98a2ac, 0xc4cad0);
    grid.rotation.x = Math.PI / 2; // GridHelper lies in XZ; the ground is XY
    this.scene.add(grid);

    this.pathGeometry.setAttribute("position", new THREE.BufferAttribute(this.pathPositions, 3));
    this.pathGeometry.setDrawRange(0, 0);
    const fullPath = new THREE.Line(
      this.pathGeometry,
      new THREE.LineBasicMaterial({ color: 0x9aa4ae, transparent: true, opacity: 0.6 }),
    );
    this.travelled = new THREE.Line(this.pathGeometry, new THREE.LineBasicMaterial({ color: 0x1d4ed8 }));
    fullPath.frustumCulled = false;
    this.travelled.frustumCulled = false;
    this.scene.add(fullPath, this.travelled);

    this.buildRobot();
    this.scene.add(this.robotGroup);
    this.resize();
    new ResizeObserver(() => this.resize()).observe(container);
  }

  private buildRobot(): void {
    const r = this.robot;
    const xs = r.legs.map((l) => l.base[0]);
    const ys = r.legs.map((l) => l.base[1]);
    const length = Math.max(...xs) - Math.min(...xs) + 0.16;
    const width = Math.max(...ys) - Math.min(...ys) + 0.08;
    const body = new THREE.Mesh(
      new THREE.BoxGeometry(length, width, 0.1),
      new THREE.MeshLambertMaterial({ color: 0x5b6b7a }),
    );
    body.position.set((Math.max(...xs) + Math.min(...xs)) / 2, (Math.max(...ys) + Math.min(...ys)) / 2, r.hip_height + 0.05);
    this.robotGroup.add(body);

    // wheels, if any, on the axle at x = axle_x (0: the body origin); wheel axis along y
    if (r.wheels !== null) {
      const { diameter, tread, axle_x } = r.wheels;
      const wheelGeometry = new THREE.CylinderGeometry(diameter / 2, diameter / 2, 0.07, 32);
      const wheelMaterial = new THREE.MeshLambertMaterial({ color: 0x222428 });
      for (const side of [1, -1]) {
        const wheel = new THREE.Mesh(wheelGeometry, wheelMaterial);
        wheel.name = "wheel";
        wheel.position.set(axle_x, (side * tread) / 2, diameter / 2);
        this.robotGroup.add(wheel);
        this.wheels.push(wheel);
      }
    }

    const segmentGeometry = new THREE.CylinderGeometry(0.018, 0.018, 1, 10);
    segmentGeometry.rotateX(Math.PI / 2); // unit length along +z
    segmentGeometry.translate(0, 0, 0.5);
    const footGeometry = new THREE.SphereGeometry(0.035, 16, 12);
    r.legs.forEach((leg, i) => {
      const legMaterial = new THREE.MeshLambertMaterial({ color: legColor(i) });
      const segments = [0, 1, 2].map(() => new THREE.Mesh(segmentGeometry, legMaterial));
      for (const segment of segments) segment.name = `leg:${leg.name}`;
      const foot = new THREE.Mesh(footGeometry, this.phaseMaterials[0]);
      foot.name = `foot:${leg.name}`;
      this.robotGroup.add(...segments, foot);

      const outline = sectorOutline(leg);
      const shape = new THREE.Shape(outline.map(([x, y]) => new THREE.Vector2(x, y)));
      const sectorFill = new THREE.Mesh(
        new THREE.ShapeGeometry(shape),
        new THREE.MeshBasicMaterial({ color: phaseColor(0), transparent: true, opacity: 0.18, depthWrite: false }),
      );
      sectorFill.position.z = 0.002;
      const border = new THREE.LineLoop(
        new THREE.BufferGeometry().setFromPoints(outline.map(([x, y]) => new THREE.Vector3(x, y, 0.003))),
        new THREE.LineBasicMaterial({ color: legColor(i) }),
      );
      border.name = `sector:${leg.name}`;
      const reference = new THREE.Mesh(
        new THREE.CircleGeometry(0.012, 12),
        new THREE.MeshBasicMaterial({ color: legColor(i) }),
      );
      reference.position.set(leg.reference_point[0], leg.reference_point[1], 0.004);
      const target = new THREE.Mesh(
        new THREE.RingGeometry(0.022, 0.036, 20),
        new THREE.MeshBasicMaterial({ color: 0xd02020, side: THREE.DoubleSide }),
      );
      target.position.z = 0.005;
      const trajectoryPositions = new Float32Array(MAX_TRAJ_POINTS * 3);
      const trajectoryGeometry = new THREE.BufferGeometry();
      trajectoryGeometry.setAttribute("position", new THREE.BufferAttribute(trajectoryPositions, 3));
      const trajectory = new THREE.Line(trajectoryGeometry, new THREE.LineBasicMaterial({ color: legColor(i) }));
      trajectory.frustumCulled = false;
      this.robotGroup.add(sectorFill, border, reference, target, trajectory);
      this.legs.push({ segments, foot, sectorFill, target, trajectory, trajectoryPositions });
    });
  }

  // The scene's objects by kind, read from the scene graph itself.
  contents(): SceneContents {
    const named = (kind: string): string[] => {
      const names: string[] = [];
      this.robotGroup.traverse((o) => {
        if (o.name.startsWith(`${kind}:`) && o.visible) names.push(o.name.slice(kind.length + 1));
      });
      return [...new Set(names)];
    };
    this.robotGroup.updateMatrixWorld(true);
    this.camera.updateMatrixWorld(true);
    const feetInView = this.legs
      .filter((view) => {
        const p = view.foot.getWorldPosition(new THREE.Vector3()).project(this.camera);
        return Math.abs(p.x) <= 1 && Math.abs(p.y) <= 1 && p.z >= -1 && p.z <= 1;
      })
      .map((view) => view.foot.name.slice("foot:".length));
    return {
      legs: named("leg"),
      feet: named("foot"),
      sectors: named("sector"),
      wheels: this.wheels.map((w) => [w.position.x, w.position.y]),
      feetInView,
    };
  }

  resize(): void {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  // The whole body path (replay), or the path so far (live, appended frame by frame).
  setPath(frames: Iterable<Frame>): void {
    this.pathCount = 0;
    for (const f of frames) this.appendPath(f);
  }

  appendPath(f: Frame): void {
    if (this.pathCount >= MAX_PATH_POINTS) {
      // keep the newer half
      this.pathPositions.copyWithin(0, (MAX_PATH_POINTS / 2) * 3);
      this.pathCount = MAX_PATH_POINTS / 2;
    }
    this.pathPositions.set([f.x, f.y, 0.006], this.pathCount * 3);
    ++this.pathCount;
    (this.pathGeometry.getAttribute("position") as THREE.BufferAttribute).needsUpdate = true;
    this.pathGeometry.setDrawRange(0, this.pathCount);
  }

  // Show the robot as in frame f; `travelledCount` frames of the path are highlighted;
  // (dirV, dirW) is the twist whose trajectories are drawn.
  setFrame(f: Frame, travelledCount: number, dirV: number, dirW: number): void {
    this.robotGroup.position.set(f.x, f.y, 0);
    this.robotGroup.rotation.set(0, 0, f.yaw);
    this.travelled.geometry.setDrawRange(0, Math.min(travelledCount, this.pathCount));

    this.robot.legs.forEach((leg, i) => {
      const lf = f.legs[i];
      const view = this.legs[i];
      if (lf === undefined || view === undefined) return;
      const q = lf.q ?? legInverseKinematics(this.robot, leg, lf.foot);
      const joints = legForwardKinematics(this.robot, leg, q);
      for (let s = 0; s < 3; ++s) placeSegment(view.segments[s] as THREE.Mesh, joints[s] as Vec3, joints[s + 1] as Vec3);
      const foot = joints[3] as Vec3;
      view.foot.position.set(foot[0], foot[1], Math.max(foot[2], 0.035));
      const material = this.phaseMaterials[lf.phase] ?? this.phaseMaterials[0];
      view.foot.material = material as THREE.Material;
      (view.sectorFill.material as THREE.MeshBasicMaterial).color.set(phaseColor(lf.phase));
      view.target.visible = lf.xd !== null;
      if (lf.xd !== null) view.target.position.set(lf.xd[0], lf.xd[1], 0.005);

      // a support foot's trajectory through the foot; a returning foot's through its target
      const through = lf.phase === 0 ? ([lf.foot[0], lf.foot[1]] as [number, number]) : lf.xd;
      const path = through === null ? [] : footTrajectory(leg, dirV, dirW, through);
      const n = Math.min(path.length, MAX_TRAJ_POINTS);
      for (let k = 0; k < n; ++k) {
        const p = path[k] as [number, number];
        view.trajectoryPositions[3 * k] = p[0];
        view.trajectoryPositions[3 * k + 1] = p[1];
        view.trajectoryPositions[3 * k + 2] = 0.008;
      }
      const geometry = view.trajectory.geometry;
      (geometry.getAttribute("position") as THREE.BufferAttribute).needsUpdate = true;
      geometry.setDrawRange(0, n);
    });

    if (this.follow) {
      const delta = this.robotGroup.position.clone().sub(this.lastRobotPosition);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
    }
    this.lastRobotPosition.copy(this.robotGroup.position);
    this.dirty = true;
  }

  // Renders when something changed; returns whether it did (an idle page costs nothing).
  render(): boolean {
    this.controls.update();
    if (!this.dirty) return false;
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
    return true;
  }
}

// The WebGL renderer's name says whether it rasterises on the CPU.
function softwareRenderer(): boolean {
  const gl = document.createElement("canvas").getContext("webgl2");
  if (gl === null) return true;
  const info = gl.getExtension("WEBGL_debug_renderer_info");
  const name = String(gl.getParameter(info === null ? gl.RENDERER : info.UNMASKED_RENDERER_WEBGL));
  gl.getExtension("WEBGL_lose_context")?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(name);
}

// Orient a unit cylinder (along +z from the origin) from a to b.
function placeSegment(mesh: THREE.Mesh, a: Vec3, b: Vec3): void {
  const from = new THREE.Vector3(...a);
  const dir = new THREE.Vector3(...b).sub(from);
  const length = dir.length();
  mesh.position.copy(from);
  if (length > 1e-9) mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), dir.divideScalar(length));
  mesh.scale.set(1, 1, Math.max(length, 1e-6));
}
