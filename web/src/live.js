// dfslam live viewer (`dfslam run --view`): polls /api/version for the paths that changed since
// what it has and fetches only those (src/viz/live_publisher.h lists them): frame chunks (each
// sent once), keyframe clouds (again only when the depth changed), the state (poses, numbers,
// edges) and the images. A page opened late asks since=0 and so gets the whole map.
// window.dfslamLive reports what was drawn and seen (for tests). Plain script, no framework.
'use strict';
(function () {
  const view = {
    ready: false, available: false, error: null, version: 0, updates: 0, phase: 'connecting',
    keyframes: 0, frustums: 0, clouds: 0, points: 0, frames: 0, trajectoryPoints: 0, groundtruthPoints: 0, sigmaWhileRunning: false, edges: 0,
    framesSeen: [], bytes: 0,
  };
  window.dfslamLive = view;
  const fmt = (v) => (v === null || v === undefined ? '–' : typeof v === 'number' ? Number(v.toPrecision(4)).toString() : String(v));
  const EDGE_COLOURS = { photometric: 0x2a8fdd, reprojection: 0xd04ad0, geometric: 0x2bb673, loop: 0xe23b3b };

  const frames = new Map();     // id -> {kf, t: [x, y, z] in the keyframe's frame, state}
  const keyframes = new Map();  // id -> {version, p: Vector3, q: Quaternion, frustum, cloud}
  let state = null;
  let settled = false;          // the finished state was followed by one more poll (see poll())
  let three = null;

  function setup3d() {
    if (typeof THREE === 'undefined' || !THREE.OrbitControls) {
      if (!document.getElementById('notice').textContent) document.getElementById('notice').textContent = 'The 3-D view is unavailable (three.js missing).';
      return null;
    }
    const holder = document.getElementById('canvas-holder');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(holder.clientWidth, holder.clientHeight);
    holder.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x111111);
    const camera = new THREE.PerspectiveCamera(60, holder.clientWidth / holder.clientHeight, 0.001, 1000);
    camera.up.set(0, -1, 0);  // the first camera's y points down
    camera.position.set(0, -1, -2);
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    const t = { renderer, scene, camera, controls, userMoved: false, trajectory: null, groundtruth: null, edges: null, current: null };
    controls.addEventListener('start', () => { t.userMoved = true; });
    controls.addEventListener('change', () => renderer.render(scene, camera));
    window.addEventListener('resize', () => {
      camera.aspect = holder.clientWidth / holder.clientHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(holder.clientWidth, holder.clientHeight);
      renderer.render(scene, camera);
    });
    return t;
  }

  // Camera frame: x right, y down, z forward (DESIGN.md section 3). The corners are the image's
  // outer pixel edges unprojected with the intrinsics, so the frustum has the camera's field of view.
  function frustumGeometry(camera, size) {
    const corner = (u, v) => [((u - camera.cx) / camera.fx) * size, ((v - camera.cy) / camera.fy) * size, size];
    const w = camera.width - 0.5, h = camera.height - 0.5;
    const c = [corner(-0.5, -0.5), corner(w, -0.5), corner(w, h), corner(-0.5, h)];
    const v = [];
    for (let i = 0; i < 4; ++i) v.push(0, 0, 0, ...c[i], ...c[i], ...c[(i + 1) % 4]);
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
    return g;
  }

  function keyframeEntry(id) {
    let k = keyframes.get(id);
    if (!k) {
      k = { version: -1, p: null, q: null, frustum: null, cloud: null, cloudData: null };
      keyframes.set(id, k);
    }
    return k;
  }

  function worldOf(frame) {
    const k = keyframes.get(frame.kf);
    if (!k || !k.p) return null;
    return new THREE.Vector3(frame.t[0], frame.t[1], frame.t[2]).applyQuaternion(k.q).add(k.p);
  }

  function extent() {
    const box = new THREE.Box3();
    for (const k of keyframes.values()) if (k.p) box.expandByPoint(k.p);
    return box;
  }

  function rebuild3d() {
    if (!three || !state) return;
    const { scene } = three;
    const box = extent();
    const size = Math.max(box.isEmpty() ? 0 : box.getSize(new THREE.Vector3()).length(), 0.5) * state.frustum_size;
    for (const [id, k] of keyframes) {
      if (!k.p) continue;
      if (!k.frustum || k.frustumSize !== size) {
        if (k.frustum) { scene.remove(k.frustum); k.frustum.geometry.dispose(); }
        k.frustum = new THREE.LineSegments(frustumGeometry(state.camera, size), new THREE.LineBasicMaterial({ color: 0x40c0ff }));
        k.frustum.userData.kind = 'frustum';
        k.frustumSize = size;
        scene.add(k.frustum);
      }
      k.frustum.position.copy(k.p);
      k.frustum.quaternion.copy(k.q);
      if (k.cloudData && !k.cloud) {
        const d = k.cloudData, g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.Float32BufferAttribute(d.xyz, 3));
        g.setAttribute('color', new THREE.Uint8BufferAttribute(d.rgb, 3, true));
        k.cloud = new THREE.Points(g, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true }));
        k.cloud.userData.kind = 'cloud';
        scene.add(k.cloud);
      }
      if (k.cloud) { k.cloud.position.copy(k.p); k.cloud.quaternion.copy(k.q); }
    }
    // The trajectory of every tracked frame, at its keyframe's current pose.
    const ids = [...frames.keys()].sort((a, b) => a - b);
    const flat = [];
    let last = null;
    for (const id of ids) {
      const f = frames.get(id);
      if (f.kf < 0) continue;
      const p = worldOf(f);
      if (p) { flat.push(p.x, p.y, p.z); last = { p, f }; }
    }
    if (three.trajectory) { scene.remove(three.trajectory); three.trajectory.geometry.dispose(); }
    const tg = new THREE.BufferGeometry();
    tg.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    three.trajectory = new THREE.Line(tg, new THREE.LineBasicMaterial({ color: 0xff8c1a }));
    scene.add(three.trajectory);
    view.trajectoryPoints = flat.length / 3;
    // The ground truth so far, aligned onto the estimate (runs with --eval).
    if (three.groundtruth) { scene.remove(three.groundtruth); three.groundtruth.geometry.dispose(); three.groundtruth = null; }
    const gt = Array.isArray(state.groundtruth) ? state.groundtruth : [];
    view.groundtruthPoints = gt.length / 3;
    if (gt.length >= 6) {
      const gg = new THREE.BufferGeometry();
      gg.setAttribute('position', new THREE.Float32BufferAttribute(gt, 3));
      three.groundtruth = new THREE.Line(gg, new THREE.LineBasicMaterial({ color: 0xbbbbbb }));
      three.groundtruth.userData.kind = 'groundtruth';
      scene.add(three.groundtruth);
    }
    // The factor graph's edges between keyframe centres, coloured by kind.
    if (three.edges) { scene.remove(three.edges); three.edges.geometry.dispose(); three.edges = null; }
    view.edges = 0;
    if (Array.isArray(state.edges)) {
      const pos = [], col = [];
      for (const [i, j, kind] of state.edges) {
        const a = keyframes.get(i), b = keyframes.get(j);
        if (!a || !b || !a.p || !b.p) continue;
        const c = new THREE.Color(EDGE_COLOURS[kind] || 0xffffff);
        pos.push(a.p.x, a.p.y, a.p.z, b.p.x, b.p.y, b.p.z);
        col.push(c.r, c.g, c.b, c.r, c.g, c.b);
        ++view.edges;
      }
      const eg = new THREE.BufferGeometry();
      eg.setAttribute('position', new THREE.Float32BufferAttribute(pos, 3));
      eg.setAttribute('color', new THREE.Float32BufferAttribute(col, 3));
      three.edges = new THREE.LineSegments(eg, new THREE.LineBasicMaterial({ vertexColors: true }));
      scene.add(three.edges);
    }
    frame(box, last);
    view.frustums = scene.children.filter((o) => o.userData.kind === 'frustum').length;
    view.clouds = scene.children.filter((o) => o.userData.kind === 'cloud').length;
    view.points = 0;
    for (const k of keyframes.values()) if (k.cloudData) view.points += k.cloudData.xyz.length / 3;
    three.renderer.render(scene, three.camera);
  }

  // Until the user moves the view: frame the keyframes; with "follow": look over the camera's shoulder.
  function frame(box, last) {
    const { camera, controls } = three;
    if (document.getElementById('follow').checked && last) {
      const k = keyframes.get(last.f.kf);
      const back = new THREE.Vector3(0, -0.3, -1).applyQuaternion(k.q).multiplyScalar(Math.max(0.3, state.frustum_size * 10));
      camera.position.copy(last.p).add(back);
      controls.target.copy(last.p);
    } else if (!three.userMoved && !box.isEmpty()) {
      const centre = box.getCenter(new THREE.Vector3());
      const radius = Math.max(box.getSize(new THREE.Vector3()).length(), 0.5);
      camera.position.copy(centre).add(new THREE.Vector3(0, -0.8 * radius, -1.2 * radius));
      camera.near = radius / 1000;
      camera.far = radius * 100;
      camera.updateProjectionMatrix();
      controls.target.copy(centre);
    }
    controls.update();
  }

  function row(table, cells, header) {
    const tr = document.createElement('tr');
    for (const c of cells) {
      const td = document.createElement(header ? 'th' : 'td');
      td.textContent = c;
      tr.appendChild(td);
    }
    table.appendChild(tr);
  }

  function showNumbers() {
    const counts = document.getElementById('counts');
    counts.textContent = '';
    row(counts, ['quantity', 'value'], true);
    for (const [key, value] of Object.entries(state.numbers)) row(counts, [key.replace(/_/g, ' '), fmt(value)]);
    const timings = document.getElementById('timings');
    timings.textContent = '';
    row(timings, ['stage', 'median', 'p95', 'count'], true);
    for (const [stage, t] of Object.entries(state.stages)) row(timings, [stage, fmt(t.median), fmt(t.p95), fmt(t.count)]);
    document.getElementById('subtitle').textContent = state.phase === 'finished'
      ? 'run finished: the final, converged map' : 'running: update ' + state.update;
    document.getElementById('frame-id').textContent = state.current.frame;
    const s = document.getElementById('frame-state');
    s.textContent = state.current.state;
    s.className = 'state ' + state.current.state;
    if (state.images.depth) document.getElementById('depth-kf').textContent = state.images.depth.keyframe;
    if (state.images.sigma)
      document.getElementById('sigma-caption').textContent = 'keyframe ' + state.images.sigma.keyframe + ' depth σ (marginal covariance of its code)';
  }

  function parseCloud(buffer) {
    const n = new DataView(buffer).getUint32(0, true);
    return { xyz: new Float32Array(buffer.slice(4, 4 + 12 * n)), rgb: new Uint8Array(buffer, 4 + 12 * n, 3 * n) };
  }

  async function poll() {
    const answer = await (await fetch('/api/version?since=' + view.version)).json();
    const changed = answer.changed.filter((p) => p.startsWith('/live/'));
    let newState = null;
    for (const path of changed) {
      if (path.startsWith('/live/frames/')) {
        const rows = await (await fetch(path)).json();
        for (const [id, , kf, x, y, z, st] of rows) frames.set(id, { kf, t: [x, y, z], state: st });
      } else if (path.startsWith('/live/clouds/')) {
        const id = Number(path.slice('/live/clouds/'.length, -'.bin'.length));
        const buffer = await (await fetch(path)).arrayBuffer();
        view.bytes += buffer.byteLength;
        const k = keyframeEntry(id);
        k.cloudData = parseCloud(buffer);
        if (k.cloud && three) { three.scene.remove(k.cloud); k.cloud.geometry.dispose(); k.cloud = null; }
      } else if (path.endsWith('.png') || path.endsWith('.jpg')) {
        document.getElementById(path.slice('/live/'.length, -'.png'.length)).src = path + '?v=' + answer.version;
      } else if (path === '/live/state.json') {
        newState = await (await fetch(path)).json();
      }
    }
    view.version = answer.version;
    if (newState) {
      state = newState;
      for (const [id, version, px, py, pz, qx, qy, qz, qw] of state.keyframes) {
        const k = keyframeEntry(id);
        k.version = version;
        if (three) { k.p = new THREE.Vector3(px, py, pz); k.q = new THREE.Quaternion(qx, qy, qz, qw); }
      }
      view.keyframes = state.keyframes.length;
      view.frames = frames.size;
      // A state fetched after the version answer can be newer than the resources that answer listed
      // (the run puts while the page reads): the page calls the run finished only after one more
      // poll, which lists whatever the finished state refers to.
      view.phase = state.phase === 'finished' && !settled ? 'finishing' : state.phase;
      if (state.phase === 'running' && state.images.sigma) view.sigmaWhileRunning = true;
      view.updates += 1;
      // The frame counts of the states seen while the run was going (tests: the numbers update live).
      if (state.phase === 'running' && view.framesSeen[view.framesSeen.length - 1] !== state.numbers.frames)
        view.framesSeen.push(state.numbers.frames);
      showNumbers();
      rebuild3d();
    }
  }

  async function loop() {
    try {
      const finishedBefore = state && state.phase === 'finished';
      await poll();
      if (finishedBefore && !settled) {
        settled = true;
        view.phase = 'finished';
      }
      view.error = null;
    } catch (e) {
      view.error = String(e);  // the run may have ended and its server with it: keep what is shown
      document.getElementById('subtitle').textContent = 'not connected (' + e + '); showing the last state';
    }
    view.ready = true;
    setTimeout(loop, state && state.phase === 'finished' ? (settled ? 2000 : 0) : (state ? state.poll_ms : 300));
  }

  try {
    three = setup3d();
    view.available = !!three;
  } catch (e) {
    view.error = String(e);
    document.getElementById('notice').textContent = '3-D view failed: ' + e;
  }
  loop();
})();
