// The 3-D replay of a run, drawn by three.js from the telemetry the page holds: the vehicle
// (pose from x, y, z and the ZYX angles roll, pitch, yaw; its rotors where the summary's scene
// block puts them), the payload (a rod from the hinge to the mass, a cable — grey when slack —
// or a chain through its link ends), the load, the wind at the vehicle as an arrow, the
// reference as a dashed path with a ghost, and the flown path up to the slider's time.
// The slider selects a telemetry row; URL hash #t=SECONDS sets it at load. After each draw the
// canvas carries data-time, data-row, data-vehicle and data-load (the drawn positions, world
// frame, m) and data-colors (distinct colours in the drawn frame), which tests read.
(function () {
  'use strict';
  var S = (window.SlungsimReport = window.SlungsimReport || {});

  /// three.js is ES modules (three.module.js imports ./three.core.js; OrbitControls imports
  /// 'three'); inline they become blob: URLs, each import pointed at the one it needs.
  function loadThree() {
    function text(id) { return document.getElementById(id).textContent; }
    function blobUrl(code) { return URL.createObjectURL(new Blob([code], { type: 'text/javascript' })); }
    function pointImports(code, pattern, url, what) {
      var n = 0, out = code.replace(pattern, function () { n++; return 'from ' + JSON.stringify(url); });
      if (n === 0) throw new Error('report: no import of ' + what + ' found to point at its inline copy (three.js layout changed?)');
      return out;
    }
    var core = blobUrl(text('lib-three-core'));
    var three = blobUrl(pointImports(text('lib-three'), /from\s*['"]\.\/three\.core\.js['"]/g, core, 'three.core.js'));
    var orbit = blobUrl(pointImports(text('lib-orbit-controls'), /from\s*['"]three['"]/g, three, 'three'));
    return Promise.all([import(three), import(orbit)]).then(function (m) { return { THREE: m[0], OrbitControls: m[1].OrbitControls }; });
  }

  function columns(tel) {
    var index = {};
    tel.columns.forEach(function (c, i) { index[c.name] = i; });
    return function (name) {
      var i = index[name] !== undefined ? index[name] : index['vehicle1_' + name];
      return i === undefined ? null : tel.values[i];
    };
  }

  function range(a) {
    var lo = Infinity, hi = -Infinity;
    for (var i = 0; i < a.length; i++) { if (a[i] < lo) lo = a[i]; if (a[i] > hi) hi = a[i]; }
    return [lo, hi];
  }

  function lineOf(THREE, points, material) {
    var g = new THREE.BufferGeometry().setFromPoints(points);
    return new THREE.Line(g, material);
  }

  function vehicleModel(THREE, scene) {
    var g = new THREE.Group(), arm = scene.arm_length_m || 0.16;
    var rotors = scene.rotor_positions_B_m || [[0, arm, 0], [0, -arm, 0], [-arm, 0, 0], [arm, 0, 0]];
    var bodyMat = new THREE.MeshStandardMaterial({ color: 0x2c3440, roughness: 0.6 });
    g.add(new THREE.Mesh(new THREE.BoxGeometry(arm * 0.5, arm * 0.5, arm * 0.18), bodyMat));
    rotors.forEach(function (p, k) {
      var v = new THREE.Vector3(p[0], p[1], p[2]), len = v.length();
      var armMesh = new THREE.Mesh(new THREE.CylinderGeometry(arm * 0.03, arm * 0.03, len, 8), bodyMat);
      armMesh.position.copy(v.clone().multiplyScalar(0.5));
      armMesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), v.clone().normalize());
      g.add(armMesh);
      var front = p[0] > 1e-9 && Math.abs(p[1]) < Math.abs(p[0]);  // the rotor ahead along +x_B
      var disc = new THREE.Mesh(new THREE.CylinderGeometry(arm * 0.38, arm * 0.38, arm * 0.03, 24),
        new THREE.MeshStandardMaterial({ color: front ? 0xd1495b : 0x1f6fd1, transparent: true, opacity: 0.75 }));
      disc.rotation.x = Math.PI / 2;  // cylinder axis (y) onto z_B
      disc.position.copy(v).add(new THREE.Vector3(0, 0, arm * 0.08));
      g.add(disc);
    });
    return g;
  }

  function lights(THREE, world) {
    world.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    var sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, -4, 8);
    world.add(sun);
  }

  function ground(THREE, world, col, groundZ) {
    var x = range(col('x')), y = range(col('y'));
    var span = Math.max(6, x[1] - x[0] + 6, y[1] - y[0] + 6), size = 2 * Math.ceil(span / 2);
    var grid = new THREE.GridHelper(size, size, 0x7a8699, 0xc3cad5);
    grid.rotation.x = Math.PI / 2;  // GridHelper lies in x-z; the world is z-up
    grid.position.set((x[0] + x[1]) / 2, (y[0] + y[1]) / 2, groundZ);
    world.add(grid);
  }

  function reference(THREE, world, col, rows) {
    var xr = col('x_ref'), yr = col('y_ref'), zr = col('z_ref');
    if (!xr) return null;
    var pts = [], step = Math.max(1, Math.floor(rows / 2000));
    for (var i = 0; i < rows; i += step) pts.push(new THREE.Vector3(xr[i], yr[i], zr[i]));
    var line = lineOf(THREE, pts, new THREE.LineDashedMaterial({ color: 0xe69f00, dashSize: 0.15, gapSize: 0.1 }));
    line.computeLineDistances();
    world.add(line);
    var ghost = new THREE.Mesh(new THREE.SphereGeometry(0.04, 12, 8), new THREE.MeshBasicMaterial({ color: 0xe69f00, wireframe: true }));
    world.add(ghost);
    return ghost;
  }

  /// The payload's line points at row i: the attachment, then a chain's link ends, the load.
  function payloadPoints(THREE, col, scene, i, attach) {
    var pts = [attach];
    for (var k = 1; k < (scene.payload_links || 1); k++) {
      var lx = col('link' + k + '_x');
      if (lx) pts.push(new THREE.Vector3(lx[i], col('link' + k + '_y')[i], col('link' + k + '_z')[i]));
    }
    pts.push(new THREE.Vector3(col('mass_x')[i], col('mass_y')[i], col('mass_z')[i]));
    return pts;
  }

  function build(T, container, data) {
    var THREE = T.THREE, tel = data.telemetry, col = columns(tel), scene = data.summary.scene || {};
    var rows = tel.rows, t = tel.values[0];
    var view = S.el('div', { class: 'replay-view' }), hud = S.el('div', { class: 'replay-hud' });
    view.appendChild(hud);
    container.appendChild(view);
    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setSize(view.clientWidth, view.clientHeight);
    view.insertBefore(renderer.domElement, hud);
    var world = new THREE.Scene();
    world.background = new THREE.Color(0xeef2f7);
    lights(THREE, world);
    ground(THREE, world, col, scene.ground_height_m !== undefined ? scene.ground_height_m : 0);
    var ghost = reference(THREE, world, col, rows);
    var vehicle = vehicleModel(THREE, scene);
    world.add(vehicle);
    var arm = scene.arm_length_m || 0.16, length = scene.payload_length_m || scene.rod_length_m || 0.2;
    var isCable = scene.payload_kind === 'cable', tension = col('tension');
    var lineMat = new THREE.LineBasicMaterial({ color: 0x333333 });
    var payload = lineOf(THREE, payloadPoints(THREE, col, scene, 0, new THREE.Vector3()), lineMat);
    world.add(payload);
    var loadRadius = scene.bob_radius_m > 0 ? scene.bob_radius_m : Math.max(0.02, 0.15 * arm);
    var load = new THREE.Mesh(new THREE.SphereGeometry(loadRadius, 20, 14),
      new THREE.MeshStandardMaterial({ color: 0x2a9d55, roughness: 0.5 }));
    world.add(load);
    var wx = col('wind_x'), wy = col('wind_y'), wz = col('wind_z');
    var arrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 1, 0x17a2b8, 0.12, 0.06);
    world.add(arrow);
    var trailPos = new Float32Array(rows * 3), xs = col('x'), ys = col('y'), zs = col('z');
    for (var i = 0; i < rows; i++) { trailPos[3 * i] = xs[i]; trailPos[3 * i + 1] = ys[i]; trailPos[3 * i + 2] = zs[i]; }
    var trailGeom = new THREE.BufferGeometry();
    trailGeom.setAttribute('position', new THREE.BufferAttribute(trailPos, 3));
    world.add(new THREE.Line(trailGeom, new THREE.LineBasicMaterial({ color: 0x7b4fb8 })));

    var camera = new THREE.PerspectiveCamera(40, view.clientWidth / view.clientHeight, 0.01, 2000);
    camera.up.set(0, 0, 1);
    vehicle.position.set(xs[0], ys[0], zs[0]);
    // Framing: the camera looks at the middle of the payload (between the vehicle and the load)
    // from the distance at which the vehicle and the payload hanging straight fill 1/1.25 of
    // the view's height (40 degree field of view), at least 1 m; it follows that midpoint.
    var extent = length + 2 * arm, d = Math.max(1.0, 1.25 * extent / (2 * Math.tan(Math.PI / 9)));
    var mid = new THREE.Vector3(xs[0], ys[0], zs[0] - length / 2);
    var dir = new THREE.Vector3(0.45, -0.85, 0.28).normalize();
    camera.position.copy(mid).addScaledVector(dir, d);
    var controls = new T.OrbitControls(camera, renderer.domElement);
    controls.target.copy(mid);
    controls.update();
    load.scale.setScalar(Math.max(1, 0.012 * d / loadRadius));  // at least ~6 px across
    return { THREE: THREE, col: col, scene: scene, rows: rows, t: t, view: view, hud: hud, renderer: renderer, world: world, camera: camera, controls: controls,
      vehicle: vehicle, payload: payload, lineMat: lineMat, isCable: isCable, tension: tension, load: load, arrow: arrow, wind: wx ? [wx, wy, wz] : null,
      ghost: ghost, trailGeom: trailGeom, arm: arm, length: length, follow: true, mid: mid.clone() };
  }

  function nearestRow(t, time) {
    var lo = 0, hi = t.length - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (t[mid] <= time) lo = mid; else hi = mid; }
    return Math.abs(t[hi] - time) < Math.abs(time - t[lo]) ? hi : lo;
  }

  function distinctColours(r) {
    var gl = r.renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(w * h * 4), seen = new Set();
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (var i = 0; i < px.length; i += 4) seen.add((px[i] << 16) | (px[i + 1] << 8) | px[i + 2]);
    return seen.size;
  }

  function pose(r, i) {
    var THREE = r.THREE, c = r.col;
    var p = new THREE.Vector3(c('x')[i], c('y')[i], c('z')[i]);
    r.vehicle.position.copy(p);
    r.vehicle.rotation.set(c('roll')[i], c('pitch')[i], c('yaw')[i], 'ZYX');  // R = Rz(yaw) Ry(pitch) Rx(roll)
    r.vehicle.updateMatrixWorld();
    var attach = new THREE.Vector3(0, 0, -(r.scene.hinge_offset_m || 0)).applyMatrix4(r.vehicle.matrixWorld);
    var pts = payloadPoints(THREE, c, r.scene, i, attach);
    r.payload.geometry.setFromPoints(pts);
    r.load.position.copy(pts[pts.length - 1]);
    if (r.isCable && r.tension) r.lineMat.color.set(r.tension[i] > 0 ? 0x333333 : 0xaab2bd);
    if (r.ghost) r.ghost.position.set(c('x_ref')[i], c('y_ref')[i], c('z_ref')[i]);
    var speed = 0;
    if (r.wind) {
      var w = new THREE.Vector3(r.wind[0][i], r.wind[1][i], r.wind[2][i]);
      speed = w.length();
      r.arrow.visible = speed > 1e-6;
      if (r.arrow.visible) {
        r.arrow.position.copy(p).add(new THREE.Vector3(0, 0, 2.2 * r.arm));
        r.arrow.setDirection(w.clone().normalize());
        r.arrow.setLength(Math.min(2, 0.08 * speed), 0.12, 0.06);
      }
    } else r.arrow.visible = false;
    r.trailGeom.setDrawRange(0, i + 1);
    var mid = p.clone().add(r.load.position).multiplyScalar(0.5);
    if (r.follow && i !== r.row) {  // keep the camera's offset to the payload's middle
      var delta = mid.clone().sub(r.mid);
      r.camera.position.add(delta);
      r.controls.target.add(delta);
      r.controls.update();
    }
    r.mid = mid;
    return speed;
  }

  function draw(r, i, measure) {
    var speed = pose(r, i), c = r.col;
    r.row = i;
    r.renderer.render(r.world, r.camera);
    var canvas = r.renderer.domElement, v = r.vehicle.position, l = r.load.position;
    canvas.setAttribute('data-time', String(r.t[i]));
    canvas.setAttribute('data-row', String(i));
    canvas.setAttribute('data-vehicle', [c('x')[i], c('y')[i], c('z')[i]].join(','));
    canvas.setAttribute('data-drawn-vehicle', [v.x, v.y, v.z].join(','));
    canvas.setAttribute('data-load', [l.x, l.y, l.z].join(','));
    if (measure) {
      var box = canvas.getBoundingClientRect();
      canvas.setAttribute('data-colors', String(distinctColours(r)));
      canvas.setAttribute('data-rect', [box.left + window.scrollX, box.top + window.scrollY, box.width, box.height].map(Math.round).join(','));
    }
    r.hud.textContent = 't = ' + r.t[i].toFixed(2) + ' s   z = ' + v.z.toFixed(2) + ' m   alpha = ' +
      (c('alpha') ? c('alpha')[i].toFixed(3) : '—') + ' rad   wind ' + speed.toFixed(1) + ' m/s';
  }

  function timeFromHash() {
    var m = /(?:^#|&)t=([-+0-9.eE]+)/.exec(window.location.hash);
    return m ? parseFloat(m[1]) : null;
  }

  function controlsBar(r, onTime) {
    var slider = S.el('input', { type: 'range', min: '0', max: String(r.rows - 1), step: '1', value: '0', id: 'replay-slider', 'aria-label': 'replay time' });
    var label = S.el('span', { class: 'time' }), play = S.el('button', { type: 'button', text: 'Play' });
    var follow = S.el('input', { type: 'checkbox', checked: '' });
    var bar = S.el('div', { class: 'replay-controls' }, [play, slider, label, S.el('label', {}, [follow, ' follow'])]);
    r.view.parentNode.appendChild(bar);
    r.view.parentNode.appendChild(S.el('p', { class: 'hint', text: 'Drag to orbit, wheel to zoom, right-drag to pan. #t=SECONDS in the address sets the time.' }));
    function set(i, measure) {
      slider.value = String(i);
      label.textContent = r.t[i].toFixed(2) + ' s';
      draw(r, i, measure);
      onTime(r.t[i]);
    }
    slider.addEventListener('input', function () { set(parseInt(slider.value, 10), false); });
    slider.addEventListener('change', function () { set(parseInt(slider.value, 10), true); });
    follow.addEventListener('change', function () { r.follow = follow.checked; });
    r.controls.addEventListener('change', function () { r.renderer.render(r.world, r.camera); });
    var playing = false, last = 0;
    function frame(now) {
      if (!playing) return;
      var target = r.t[r.row] + (now - last) / 1000;
      last = now;
      if (target >= r.t[r.rows - 1]) { playing = false; play.textContent = 'Play'; }
      set(nearestRow(r.t, target), !playing);
      if (playing) requestAnimationFrame(frame);
    }
    play.addEventListener('click', function () {
      playing = !playing;
      play.textContent = playing ? 'Pause' : 'Play';
      if (playing) { if (r.row >= r.rows - 1) set(0, false); last = performance.now(); requestAnimationFrame(frame); }
    });
    window.addEventListener('hashchange', function () { var h = timeFromHash(); if (h !== null) set(nearestRow(r.t, h), true); });
    var t0 = timeFromHash();
    set(t0 === null ? 0 : nearestRow(r.t, t0), true);
    return { setTime: function (time) { set(nearestRow(r.t, time), true); } };
  }

  /// Builds the replay in `container`; resolves to {setTime(t)} once the first frame is drawn.
  S.startReplay = function (container, data, onTime) {
    if (!data.telemetry.rows) { container.appendChild(S.el('p', { text: 'No telemetry rows to replay.' })); return Promise.resolve(null); }
    return loadThree().then(function (T) {
      S.mark('three');
      var r = build(T, container, data);
      S.mark('scene');
      var bar = controlsBar(r, onTime);
      S.mark('frame');
      return bar;
    });
  };
})();
