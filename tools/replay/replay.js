// telos replay page: draws one trial from TELOS_REPLAY (written by `telos replay`, format in
// docs/replay.md) with three.js. The world frame is the robot's base frame, z up, metres.
//
// The URL fragment drives the page, so a test or a link can open it at a given state:
//   #tick=K           show tick K (0-based trace row)
//   &estimator=NAME   colour and size the goals by that estimator's belief
//   &arm=hidden       leave the arm out (a check that the arm is what a screenshot shows)
//   &play=1           start playing
// After the first frame the body carries data-ready="1", the numbers of link, object and goal
// meshes in the scene (data-links, data-objects, data-goals), and data-arm-bbox: the arm's
// bounding box on the page in CSS pixels (x0,y0,x1,y1). Per tick it carries data-tick,
// data-reference-points (points of the reference path drawn, 0 for none) and data-hit-link (the
// link drawn red because the tick's motion was rejected, empty otherwise).
(function () {
  'use strict';
  const D = TELOS_REPLAY;
  const N = D.ticks;
  const GOAL_COLOURS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#8c564b', '#e377c2',
                        '#7f7f7f', '#bcbd22', '#17becf', '#ff7f0e'];
  const ARM_COLOUR = 0x2f6fc0;
  const ARM_HIT_COLOUR = 0xd01010;
  const BACKGROUND = 0xffffff;
  const ARROW_SCALE = 2.0;  // metres of arrow per m/s of command

  const state = { tick: 0, estimator: D.estimators[D.estimators.length - 1], playing: false,
                  speed: 1, armHidden: false, lastTime: null, accumulator: 0 };

  // ---- the URL fragment ----
  function readFragment() {
    const out = {};
    for (const part of location.hash.replace(/^#/, '').split('&')) {
      const eq = part.indexOf('=');
      if (eq > 0) out[decodeURIComponent(part.slice(0, eq))] = decodeURIComponent(part.slice(eq + 1));
    }
    return out;
  }

  // ---- three.js scene ----
  const view = document.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(BACKGROUND);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
  camera.up.set(0, 0, 1);
  const orbit = { target: new THREE.Vector3(0.3, -0.12, 0.2), radius: 1.55, azimuth: -0.75,
                  elevation: 0.5 };
  function placeCamera() {
    const c = Math.cos(orbit.elevation);
    camera.position.set(orbit.target.x + orbit.radius * c * Math.cos(orbit.azimuth),
                        orbit.target.y + orbit.radius * c * Math.sin(orbit.azimuth),
                        orbit.target.z + orbit.radius * Math.sin(orbit.elevation));
    camera.lookAt(orbit.target);
  }
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  const sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // A capsule along local z: a lathe of two half circles joined by a straight side.
  function capsuleGeometry(radius, length) {
    const points = [];
    const steps = 8;
    for (let i = 0; i <= steps; ++i) {
      const a = -Math.PI / 2 + (i / steps) * (Math.PI / 2);
      points.push(new THREE.Vector2(radius * Math.cos(a), -length / 2 + radius * Math.sin(a)));
    }
    for (let i = 0; i <= steps; ++i) {
      const a = (i / steps) * (Math.PI / 2);
      points.push(new THREE.Vector2(radius * Math.cos(a), length / 2 + radius * Math.sin(a)));
    }
    points[0].x = 1e-6;
    points[points.length - 1].x = 1e-6;
    const g = new THREE.LatheGeometry(points, 20);
    g.rotateX(Math.PI / 2);  // lathe axis y -> z
    return g;
  }

  function shapeGeometry(s) {
    if (s.kind === 'box') return new THREE.BoxGeometry(s.size[0], s.size[1], s.size[2]);
    if (s.kind === 'cylinder') {
      const g = new THREE.CylinderGeometry(s.radius, s.radius, s.length, 24);
      g.rotateX(Math.PI / 2);  // three.js cylinders lie along y; ours along z
      return g;
    }
    return capsuleGeometry(s.radius, s.length);
  }

  function setPose(object, p, offset) {
    object.position.set(p[offset], p[offset + 1], p[offset + 2]);
    object.quaternion.set(p[offset + 3], p[offset + 4], p[offset + 5], p[offset + 6]);
  }

  const objectMeshes = D.objects.map(function (o, i) {
    const colour = o.table ? 0xc8a878 : new THREE.Color().setHSL((0.08 + 0.13 * i) % 1, 0.45, 0.55);
    const m = new THREE.Mesh(shapeGeometry(o),
                             new THREE.MeshLambertMaterial({ color: colour, transparent: !o.table,
                                                             opacity: o.table ? 1 : 0.85 }));
    setPose(m, o.pose, 0);
    m.userData.role = 'object';
    m.name = o.name;
    scene.add(m);
    return m;
  });

  const arm = new THREE.Group();
  scene.add(arm);
  const linkMeshes = D.links.map(function (l) {
    const m = new THREE.Mesh(shapeGeometry(l), new THREE.MeshLambertMaterial({ color: ARM_COLOUR }));
    m.userData.role = 'link';
    m.name = l.name;
    arm.add(m);
    return m;
  });

  function labelSprite(text) {
    const canvas = document.createElement('canvas');
    canvas.width = 256;
    canvas.height = 64;
    const c = canvas.getContext('2d');
    c.font = '34px sans-serif';
    c.fillStyle = '#222';
    c.textBaseline = 'middle';
    c.fillText(text, 4, 32);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas),
                                                               depthTest: false }));
    sprite.scale.set(0.2, 0.05, 1);
    sprite.center.set(0, 0.5);
    sprite.userData.role = 'label';
    return sprite;
  }

  const goalMeshes = D.goals.map(function (g, i) {
    const m = new THREE.Mesh(new THREE.SphereGeometry(0.018, 20, 14),
                             new THREE.MeshLambertMaterial({ color: GOAL_COLOURS[i % 10] }));
    m.position.set(g.position[0], g.position[1], g.position[2]);
    m.userData.role = 'goal';
    m.name = g.name;
    scene.add(m);
    const label = labelSprite(g.name);
    label.position.set(g.position[0], g.position[1], g.position[2] + 0.05);
    scene.add(label);
    return m;
  });
  const truthRing = new THREE.Mesh(new THREE.TorusGeometry(0.05, 0.005, 8, 32),
                                   new THREE.MeshBasicMaterial({ color: 0xcc8800 }));
  truthRing.userData.role = 'marker';
  scene.add(truthRing);

  // End-effector path so far, collision ticks, reference paths.
  function lineOf(points, colour) {
    const g = new THREE.BufferGeometry();
    const flat = new Float32Array(points.length * 3);
    points.forEach(function (p, i) { flat[3 * i] = p[0]; flat[3 * i + 1] = p[1]; flat[3 * i + 2] = p[2]; });
    g.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    return new THREE.Line(g, new THREE.LineBasicMaterial({ color: colour }));
  }
  const eePath = lineOf(D.ee, 0x333333);
  eePath.userData.role = 'path';
  scene.add(eePath);
  const hitPoints = (function () {
    const g = new THREE.BufferGeometry();
    const flat = new Float32Array(Math.max(1, D.collisions.length) * 3);
    D.collisions.forEach(function (c, i) {
      const p = D.ee[c.tick];
      flat[3 * i] = p[0]; flat[3 * i + 1] = p[1]; flat[3 * i + 2] = p[2];
    });
    g.setAttribute('position', new THREE.BufferAttribute(flat, 3));
    g.setDrawRange(0, 0);
    const pts = new THREE.Points(g, new THREE.PointsMaterial({ color: 0xd01010, size: 6,
                                                               sizeAttenuation: false }));
    pts.userData.role = 'collisions';
    scene.add(pts);
    return pts;
  })();
  const referenceLines = D.references.map(function (r) {
    const line = lineOf(r.path.length ? r.path : [[0, 0, 0]],
                        GOAL_COLOURS[r.goal % 10]);
    line.material.transparent = true;
    line.material.opacity = 0.8;
    line.userData.role = 'reference';
    line.visible = false;
    scene.add(line);
    return line;
  });
  const uhArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, 0x1060ff);
  const ubArrow = new THREE.ArrowHelper(new THREE.Vector3(1, 0, 0), new THREE.Vector3(), 0.1, 0xff7000);
  scene.add(uhArrow);
  scene.add(ubArrow);

  // Collisions by tick, and the link index by name (to colour the colliding link).
  const hitByTick = new Map(D.collisions.map(function (c) { return [c.tick, c]; }));
  const collisionTicksBefore = [];  // count of collision ticks < k, for the drawn points
  (function () {
    let j = 0;
    for (let k = 0; k <= N; ++k) {
      while (j < D.collisions.length && D.collisions[j].tick < k) ++j;
      collisionTicksBefore.push(j);
    }
  })();
  const linkIndex = new Map(D.links.map(function (l, i) { return [l.name, i]; }));

  // ---- panel ----
  const $ = function (id) { return document.getElementById(id); };
  const selector = $('estimator');
  D.estimators.forEach(function (e) {
    const o = document.createElement('option');
    o.value = e;
    o.textContent = e;
    selector.appendChild(o);
  });
  const headRow = document.querySelector('#beliefs thead tr');
  D.estimators.forEach(function (e) {
    const th = document.createElement('th');
    th.textContent = e;
    th.dataset.estimator = e;
    headRow.appendChild(th);
  });
  const beliefCells = D.goal_names.map(function (g, gi) {
    const tr = document.createElement('tr');
    tr.dataset.goal = g;
    const name = document.createElement('td');
    name.textContent = g;
    name.style.color = GOAL_COLOURS[gi % 10];
    tr.appendChild(name);
    const cells = {};
    D.estimators.forEach(function (e) {
      const td = document.createElement('td');
      td.className = 'num';
      td.dataset.estimator = e;
      td.dataset.goal = g;
      tr.appendChild(td);
      cells[e] = td;
    });
    document.querySelector('#beliefs tbody').appendChild(tr);
    return { row: tr, cells: cells };
  });
  $('legend').innerHTML = '<span style="color:#1060ff">&#9632; u_h</span>' +
    '<span style="color:#ff7000">&#9632; u_blend</span><span style="color:#cc8800">&#9711; true goal</span>' +
    '<span style="color:#d01010">&#9679; rejected (collision)</span>';
  const scrubber = $('scrubber');
  scrubber.max = String(N - 1);

  // ---- plots ----
  const plots = ['plot-belief', 'plot-alpha', 'plot-mode'].map(function (id) {
    return { canvas: $(id), base: document.createElement('canvas') };
  });
  function plotX(p, k) { return 30 + (p.w - 36) * (N > 1 ? k / (N - 1) : 0); }
  function drawSeries(c, p, values, lo, hi, colour) {
    c.strokeStyle = colour;
    c.lineWidth = 1.2;
    c.beginPath();
    const stride = Math.max(1, Math.floor(N / (p.w * 2)));
    for (let k = 0; k < N; k += stride) {
      const y = 4 + (p.h - 16) * (1 - (values(k) - lo) / (hi - lo || 1));
      if (k === 0) c.moveTo(plotX(p, k), y); else c.lineTo(plotX(p, k), y);
    }
    c.stroke();
  }
  function drawBasePlots() {
    const b = D.beliefs[state.estimator];
    plots.forEach(function (p, i) {
      const rect = p.canvas.getBoundingClientRect();
      p.w = Math.max(100, Math.round(rect.width));
      p.h = Math.max(40, Math.round(rect.height));
      p.canvas.width = p.base.width = p.w;
      p.canvas.height = p.base.height = p.h;
      const c = p.base.getContext('2d');
      c.fillStyle = '#fff';
      c.fillRect(0, 0, p.w, p.h);
      c.fillStyle = '#666';
      c.font = '10px sans-serif';
      if (i === 0) {
        c.fillText('belief (' + state.estimator + ')', 32, 10);
        D.goal_names.forEach(function (g, gi) {
          drawSeries(c, p, function (k) { return b.p[k][gi]; }, 0, 1, GOAL_COLOURS[gi % 10]);
        });
      } else if (i === 1) {
        c.fillText('\u03b1', 20, 12);
        drawSeries(c, p, function (k) { return D.alpha[k]; }, 0, 1, '#e07b00');
      } else {
        const names = D.mode_names;
        c.fillText('mode', 2, 12);
        names.forEach(function (m, mi) {
          c.fillText(m, 32 + 70 * mi, p.h - 2);
        });
        drawSeries(c, p, function (k) { return D.mode[k]; }, 0, Math.max(1, names.length - 1), '#444');
      }
      c.fillStyle = 'rgba(208,16,16,0.5)';
      D.collisions.forEach(function (h) { c.fillRect(plotX(p, h.tick), p.h - 12, 1, 8); });
    });
  }
  function drawCursor() {
    plots.forEach(function (p) {
      const c = p.canvas.getContext('2d');
      c.drawImage(p.base, 0, 0);
      c.strokeStyle = '#000';
      c.beginPath();
      c.moveTo(plotX(p, state.tick) + 0.5, 0);
      c.lineTo(plotX(p, state.tick) + 0.5, p.h);
      c.stroke();
    });
  }

  // ---- one tick ----
  function fmt(x) { return String(x); }
  function showTick() {
    const k = state.tick;
    const poses = D.link_poses[k];
    linkMeshes.forEach(function (m, i) {
      setPose(m, poses, 7 * i);
      m.material.color.setHex(ARM_COLOUR);
    });
    arm.visible = !state.armHidden;
    const hit = hitByTick.get(k);
    if (hit && linkIndex.has(hit.a)) linkMeshes[linkIndex.get(hit.a)].material.color.setHex(ARM_HIT_COLOUR);
    $('collision').textContent = hit ? 'motion rejected: ' + hit.a + ' \u2013 ' + hit.b : '';
    document.body.dataset.hitLink = hit && linkIndex.has(hit.a) ? hit.a : '';

    const b = D.beliefs[state.estimator];
    const map = b.map[k];
    goalMeshes.forEach(function (m, gi) {
      const p = b.p[k][gi];
      const s = 0.6 + 1.8 * Math.sqrt(Math.max(0, p));
      m.scale.set(s, s, s);
      const base = new THREE.Color(GOAL_COLOURS[gi % 10]);
      m.material.color.copy(new THREE.Color(0xdddddd).lerp(base, Math.min(1, 0.25 + p)));
      m.material.emissive.setHex(gi === map ? 0x333333 : 0x000000);
    });
    const truth = D.true_goal[k];
    truthRing.position.copy(goalMeshes[truth].position);
    truthRing.lookAt(camera.position);

    eePath.geometry.setDrawRange(0, k + 1);
    hitPoints.geometry.setDrawRange(0, collisionTicksBefore[k + 1]);
    let active = -1;
    D.references.forEach(function (r, i) { if (r.tick <= k) active = i; });
    referenceLines.forEach(function (l, i) { l.visible = i === active; });
    document.body.dataset.referencePoints = String(active >= 0 ? D.references[active].path.length : 0);

    const ee = new THREE.Vector3(D.ee[k][0], D.ee[k][1], D.ee[k][2]);
    [[uhArrow, D.uh[k]], [ubArrow, D.ub[k]]].forEach(function (pair) {
      const v = new THREE.Vector3(pair[1][0], pair[1][1], pair[1][2]);
      const len = v.length() * ARROW_SCALE;
      pair[0].visible = len > 1e-4;
      if (pair[0].visible) {
        pair[0].position.copy(ee);
        pair[0].setDirection(v.normalize());
        pair[0].setLength(len, Math.min(0.03, 0.3 * len), Math.min(0.015, 0.15 * len));
      }
    });

    $('tick').textContent = k + ' / ' + (N - 1);
    $('time').textContent = fmt(D.t[k]) + ' s';
    $('mode').textContent = D.mode_names[D.mode[k]];
    $('operator').textContent = D.operator.length ? D.operator_names[D.operator[k]] : '';
    $('true-goal').textContent = D.goal_names[truth];
    $('map').textContent = D.goal_names[map];
    $('confidence').textContent = fmt(b.confidence[k]);
    $('alpha').textContent = fmt(D.alpha[k]);
    $('alpha-bar').style.width = (100 * Math.min(1, Math.max(0, D.alpha[k]))) + '%';
    $('assist-goal').textContent = D.assist_goal.length ? D.assist_goal_names[D.assist_goal[k]] : '';
    const speed = function (u) { return Math.hypot(u[0], u[1], u[2]).toFixed(3); };
    $('speeds').textContent = speed(D.uh[k]) + ', ' + speed(D.ub[k]) + ' m/s';
    beliefCells.forEach(function (row, gi) {
      D.estimators.forEach(function (e) {
        // Four decimals to read; the trace's exact number in data-p (and as the tooltip).
        const p = D.beliefs[e].p[k][gi];
        row.cells[e].textContent = p.toFixed(4);
        row.cells[e].dataset.p = String(p);
        row.cells[e].title = String(p);
      });
      row.row.className = (gi === map ? 'map ' : '') + (gi === truth ? 'truth' : '');
    });
    document.querySelectorAll('#beliefs [data-estimator]').forEach(function (el) {
      el.style.background = el.dataset.estimator === state.estimator ? '#f3f6ff' : '';
    });
    document.body.dataset.tick = String(k);
    scrubber.value = String(k);
    drawCursor();
    render();
  }

  function render() {
    const w = Math.max(200, view.clientWidth);
    const h = Math.max(150, view.clientHeight);
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    placeCamera();
    renderer.render(scene, camera);
    armBox(w, h);
  }

  // The arm's box on the page: its links' corners projected through the camera.
  function armBox(w, h) {
    const rect = renderer.domElement.getBoundingClientRect();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const box = new THREE.Box3();
    const corner = new THREE.Vector3();
    linkMeshes.forEach(function (m) {
      box.setFromObject(m);
      for (let i = 0; i < 8; ++i) {
        corner.set(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y,
                   i & 4 ? box.max.z : box.min.z).project(camera);
        const x = rect.left + (corner.x + 1) / 2 * w;
        const y = rect.top + (1 - corner.y) / 2 * h;
        x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
      }
    });
    document.body.dataset.armBbox = [x0, y0, x1, y1].map(function (v) { return Math.round(v); }).join(',');
  }

  function seek(k) {
    state.tick = Math.max(0, Math.min(N - 1, Math.round(k)));
    showTick();
  }

  // ---- controls ----
  function setPlaying(on) {
    state.playing = on && N > 1;
    $('play').textContent = state.playing ? 'pause' : 'play';
    state.lastTime = null;
    if (state.playing) requestAnimationFrame(frame);
  }
  function frame(now) {
    if (!state.playing) return;
    if (state.lastTime !== null) {
      state.accumulator += (now - state.lastTime) / 1000 * state.speed;
      const ticks = Math.floor(state.accumulator / D.dt);
      if (ticks > 0) {
        state.accumulator -= ticks * D.dt;
        if (state.tick + ticks >= N - 1) { seek(N - 1); setPlaying(false); return; }
        seek(state.tick + ticks);
      }
    }
    state.lastTime = now;
    requestAnimationFrame(frame);
  }
  $('play').addEventListener('click', function () { setPlaying(!state.playing); });
  $('step-back').addEventListener('click', function () { setPlaying(false); seek(state.tick - 1); });
  $('step-forward').addEventListener('click', function () { setPlaying(false); seek(state.tick + 1); });
  $('speed').addEventListener('change', function () { state.speed = Number($('speed').value); });
  scrubber.addEventListener('input', function () { setPlaying(false); seek(Number(scrubber.value)); });
  selector.addEventListener('change', function () {
    state.estimator = selector.value;
    drawBasePlots();
    showTick();
  });
  plots.forEach(function (p) {
    p.canvas.addEventListener('click', function (e) {
      const rect = p.canvas.getBoundingClientRect();
      seek((e.clientX - rect.left - 30) / (p.w - 36) * (N - 1));
    });
  });
  let drag = null;
  renderer.domElement.addEventListener('mousedown', function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener('mouseup', function () { drag = null; });
  window.addEventListener('mousemove', function (e) {
    if (!drag) return;
    orbit.azimuth -= (e.clientX - drag[0]) * 0.01;
    orbit.elevation = Math.max(-1.5, Math.min(1.5, orbit.elevation + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    render();
  });
  renderer.domElement.addEventListener('wheel', function (e) {
    e.preventDefault();
    orbit.radius = Math.max(0.3, Math.min(8, orbit.radius * (e.deltaY > 0 ? 1.1 : 0.9)));
    render();
  }, { passive: false });
  window.addEventListener('resize', function () { drawBasePlots(); showTick(); });

  function applyFragment() {
    const f = readFragment();
    if (f.estimator && D.beliefs[f.estimator]) state.estimator = f.estimator;
    selector.value = state.estimator;
    state.armHidden = f.arm === 'hidden';
    drawBasePlots();
    seek(f.tick !== undefined ? Number(f.tick) : state.tick);
    if (f.play === '1') setPlaying(true);
  }
  window.addEventListener('hashchange', applyFragment);
  applyFragment();

  const count = function (role) {
    let n = 0;
    scene.traverse(function (o) { if (o.isMesh && o.userData.role === role) ++n; });
    return n;
  };
  document.body.dataset.links = String(count('link'));
  document.body.dataset.objects = String(count('object'));
  document.body.dataset.goals = String(count('goal'));
  document.body.dataset.ready = '1';
})();
