// dfslam report page: the numbers, and a three.js view of the map, keyframe frustums, the estimated
// trajectory and the aligned ground truth. Plain script, no framework; the run's data is the JSON
// in #run-data (src/viz/report_data.h). window.dfslamView reports what was drawn (for tests).
'use strict';
(function () {
  const data = JSON.parse(document.getElementById('run-data').textContent);
  const summary = data.summary || {};
  const fmt = (v, digits) => (typeof v === 'number' ? Number(v.toPrecision(digits || 4)).toString() : String(v));

  function row(table, cells, header) {
    const tr = document.createElement('tr');
    for (const c of cells) {
      const td = document.createElement(header ? 'th' : 'td');
      td.textContent = c;
      tr.appendChild(td);
    }
    table.appendChild(tr);
  }

  function fillNumbers() {
    document.getElementById('subtitle').textContent =
      'source ' + (summary.source || '?') + ', mode ' + (summary.mode || '?') + ', factors ' + (summary.factors || '?');
    const counts = document.getElementById('counts');
    row(counts, ['quantity', 'value'], true);
    const eval_ = summary.eval || {};
    const rows = [
      ['frames', data.counts.frames], ['keyframes', data.counts.keyframes],
      ['one-way frames', data.counts.one_way_frames], ['lost', data.counts.lost],
      ['relocalised', data.counts.relocalised], ['loops (local)', data.counts.loops_local],
      ['fps', summary.fps], ['wall time [s]', summary.wall_s],
    ];
    if (data.ate) rows.push(['ATE Sim3 RMSE [m] (this report)', data.ate.rmse_m], ['ATE scale', data.ate.scale], ['ATE pairs', data.ate.pairs]);
    for (const key of ['ate_sim3_rmse_m', 'rpe_trans_rmse_m', 'rpe_rot_rmse_deg', 'depth_absrel', 'depth_pc110', 'path_length_m'])
      if (key in eval_) rows.push([key + ' (summary.json)', eval_[key]]);
    for (const [name, value] of rows) if (value !== undefined) row(counts, [name, fmt(value)]);
    const timings = document.getElementById('timings');
    row(timings, ['stage', 'median', 'p95', 'count'], true);
    for (const [stage, t] of Object.entries(summary.timing_ms || {})) row(timings, [stage, fmt(t.median), fmt(t.p95), t.count]);
    document.getElementById('point-count').textContent =
      (data.points.positions.length / 3) + ' of ' + data.points.count_total + ' points';
  }

  function line(THREE, flat, colour) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(flat, 3));
    return new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: colour }));
  }

  // Camera frame: x right, y down, z forward (DESIGN.md section 3). With the run's intrinsics the
  // corners are the image's outer pixel edges unprojected at depth `size` (its real field of view,
  // an off-centre principal point included); without them, fovDeg across a 4:3 image.
  function frustum(THREE, keyframe, size, fovDeg, camera) {
    let c;
    if (camera) {
      const corner = (u, v) => [((u - camera.cx) / camera.fx) * size, ((v - camera.cy) / camera.fy) * size, size];
      const w = camera.width - 0.5, h = camera.height - 0.5;
      c = [corner(-0.5, -0.5), corner(w, -0.5), corner(w, h), corner(-0.5, h)];
    } else {
      const hx = size * Math.tan((fovDeg * Math.PI) / 360), hy = 0.75 * hx;
      c = [[-hx, -hy, size], [hx, -hy, size], [hx, hy, size], [-hx, hy, size]];
    }
    const v = [];
    for (let i = 0; i < 4; ++i) v.push(0, 0, 0, ...c[i], ...c[i], ...c[(i + 1) % 4]);
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(v, 3));
    const object = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: 0x40c0ff }));
    object.quaternion.set(keyframe.q[0], keyframe.q[1], keyframe.q[2], keyframe.q[3]);
    object.position.set(keyframe.p[0], keyframe.p[1], keyframe.p[2]);
    object.userData.kind = 'frustum';
    return object;
  }

  function build3d(THREE) {
    const holder = document.getElementById('canvas-holder');
    const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(holder.clientWidth, holder.clientHeight);
    holder.appendChild(renderer.domElement);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0x111111);

    const points = new THREE.BufferGeometry();
    points.setAttribute('position', new THREE.Float32BufferAttribute(data.points.positions, 3));
    points.setAttribute('color', new THREE.Uint8BufferAttribute(data.points.colours, 3, true));
    scene.add(new THREE.Points(points, new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true })));
    if (data.groundtruth.length) scene.add(line(THREE, data.groundtruth, 0xbbbbbb));
    if (data.trajectory.length) scene.add(line(THREE, data.trajectory, 0xff8c1a));
    let frustums = 0;
    for (const kf of data.keyframes) {
      scene.add(frustum(THREE, kf, data.frustum.size_m, data.frustum.fov_deg, data.frustum.camera));
      ++frustums;
    }

    // Frame the trajectory (or the map when there is no trajectory).
    const box = new THREE.Box3();
    const framed = data.trajectory.length ? data.trajectory : data.points.positions;
    for (let i = 0; i + 2 < framed.length; i += 3) box.expandByPoint(new THREE.Vector3(framed[i], framed[i + 1], framed[i + 2]));
    const centre = box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
    const radius = box.isEmpty() ? 1 : Math.max(box.getSize(new THREE.Vector3()).length(), 0.2);
    const camera = new THREE.PerspectiveCamera(60, holder.clientWidth / holder.clientHeight, radius / 1000, radius * 100);
    camera.up.set(0, -1, 0);  // the first camera's y points down
    camera.position.copy(centre).add(new THREE.Vector3(0, -0.8 * radius, -1.2 * radius));
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.copy(centre);
    controls.update();

    const render = () => renderer.render(scene, camera);
    controls.addEventListener('change', render);
    window.addEventListener('resize', () => {
      camera.aspect = holder.clientWidth / holder.clientHeight;
      camera.updateProjectionMatrix();
      renderer.setSize(holder.clientWidth, holder.clientHeight);
      render();
    });
    render();
    return { frustums: scene.children.filter((o) => o.userData.kind === 'frustum').length, added: frustums };
  }

  fillNumbers();
  const view = { ready: false, available: false, frustums: 0, error: null };
  try {
    if (typeof THREE !== 'undefined' && THREE.OrbitControls) {
      Object.assign(view, build3d(THREE), { available: true });
    }
  } catch (e) {
    view.error = String(e);
    document.getElementById('notice').textContent = '3-D view failed: ' + e;
  }
  view.ready = true;
  window.dfslamView = view;
})();
