#pragma once
/// @file viewer/player_script.hpp
/// The viewer page's player (plain JavaScript over three.js r111): reads
/// window.TRIPODYN_MOTION (viewer/page.hpp) and draws links, joints, feet,
/// the ground, the support polygon and the feet's forces, with play/pause,
/// a time slider, speed, mouse orbit, and window.tripodynViewer for tests
/// (docs/viewer.md).

namespace tripodyn::viewer {

inline constexpr const char* player_script = R"tripodyn_js(
// tripodyn viewer: animates the poses `tripodyn view` computed (data: window.TRIPODYN_MOTION).
// World axes: z up. Each frame pose is 12 numbers, 3 x 4 column-major (rotation columns, origin).
(function () {
  'use strict';
  var D = window.TRIPODYN_MOTION;
  var nf = D.frames.length, nc = D.contacts.length, nrows = D.t.length;

  function origin(row, f) { var T = D.T[row]; return new THREE.Vector3(T[12 * f + 9], T[12 * f + 10], T[12 * f + 11]); }
  function contactAt(row, c) { var P = D.P[row]; return new THREE.Vector3(P[3 * c], P[3 * c + 1], P[3 * c + 2]); }
  // The sample at or before t, and the weight of the next one (linear interpolation between samples).
  function locate(t) {
    if (t <= D.t[0]) return { i: 0, w: 0 };
    if (t >= D.t[nrows - 1]) return { i: nrows - 1, w: 0 };
    var lo = 0, hi = nrows - 1;
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (D.t[mid] <= t) lo = mid; else hi = mid; }
    var span = D.t[hi] - D.t[lo];
    return { i: lo, w: span > 0 ? (t - D.t[lo]) / span : 0 };
  }
  function lerp(a, b, w) { return a.clone().lerp(b, w); }
  function footPosition(name, t) {
    var c = D.contacts.indexOf(name);
    if (c < 0) throw new Error('no contact named ' + name);
    var s = locate(t), a = contactAt(s.i, c);
    var p = s.w > 0 ? lerp(a, contactAt(s.i + 1, c), s.w) : a;
    return [p.x, p.y, p.z];
  }

  var canvasHost = document.getElementById('view');
  var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f0);
  canvasHost.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 0.9));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // Size of the scene: the extent of every frame origin and foot over the motion.
  var box = new THREE.Box3();
  for (var r = 0; r < nrows; r += Math.max(1, Math.floor(nrows / 200))) {
    for (var f = 0; f < nf; ++f) box.expandByPoint(origin(r, f));
    for (var c = 0; c < nc; ++c) box.expandByPoint(contactAt(r, c));
  }
  box.expandByPoint(new THREE.Vector3(0, 0, 0));
  var size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.1);
  var centre = box.getCenter(new THREE.Vector3());
  var thickness = D.thickness > 0 ? D.thickness : 0.02 * size;

  var step = Math.pow(10, Math.floor(Math.log10(size / 2)));  // a round spacing: 20 cells, 2 to 20 model sizes across
  var grid = new THREE.GridHelper(20 * step, 20, 0x999999, 0xcccccc);
  grid.rotation.x = Math.PI / 2;  // the grid in the world's x-y plane (z up)
  scene.add(grid);

  var camera = new THREE.PerspectiveCamera(40, 1, size / 100, size * 100);
  camera.up.set(0, 0, 1);
  camera.position.set(centre.x + 0.6 * size, centre.y - 0.8 * size, Math.max(box.max.z, 0) + 0.5 * size);  // above the ground
  var controls = THREE.OrbitControls ? new THREE.OrbitControls(camera, renderer.domElement) : null;
  if (controls) { controls.target.copy(centre); controls.update(); } else camera.lookAt(centre);

  // Links: a cylinder from each frame's parent origin (the world origin for a root) to its origin,
  // and from a contact's frame origin to the contact point; joints and feet as spheres.
  var linkMat = new THREE.MeshLambertMaterial({ color: 0x4a6fa5 });
  var jointMat = new THREE.MeshLambertMaterial({ color: 0x333333 });
  var footMat = new THREE.MeshLambertMaterial({ color: 0xd0582a });
  var cylinder = new THREE.CylinderBufferGeometry(1, 1, 1, 12);
  var sphere = new THREE.SphereBufferGeometry(1, 16, 12);
  var links = [];
  function addLink(from, to) {
    var m = new THREE.Mesh(cylinder, linkMat);
    scene.add(m);
    links.push({ mesh: m, from: from, to: to });
  }
  // A root frame's link from the world origin only where it stays put (a fixed base's mount, as leg3's
  // platform radius); a floating base's root moves, and a rod from the origin to it would be no body.
  function fixedOrigin(f) {
    for (var r = 1; r < nrows; ++r) if (origin(r, f).distanceTo(origin(0, f)) > 1e-9) return false;
    return true;
  }
  for (var f2 = 0; f2 < nf; ++f2)
    if (D.parents[f2] >= 0 || fixedOrigin(f2)) addLink(D.parents[f2] < 0 ? null : { frame: D.parents[f2] }, { frame: f2 });
  for (var c2 = 0; c2 < nc; ++c2) addLink({ frame: D.contact_frames[c2] }, { contact: c2 });
  var joints = [], feet = [];
  for (var f3 = 0; f3 < nf; ++f3) {
    var j = new THREE.Mesh(sphere, jointMat);
    j.scale.setScalar(0.8 * thickness);
    scene.add(j);
    joints.push(j);
  }
  for (var c3 = 0; c3 < nc + D.pinned.length; ++c3) {
    var s = new THREE.Mesh(sphere, footMat);
    s.scale.setScalar(1.5 * thickness);
    scene.add(s);
    feet.push(s);
  }
  var polygon = new THREE.LineLoop(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0x2a9d4a }));
  scene.add(polygon);
  var arrows = [];
  for (var c4 = 0; c4 < nc && D.F; ++c4) {
    var a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 1, 0xc0392b);
    scene.add(a);
    arrows.push(a);
  }

  function pointOf(end, row) {
    if (end === null) return new THREE.Vector3(0, 0, 0);
    return end.frame !== undefined ? origin(row, end.frame) : contactAt(row, end.contact);
  }
  var yAxis = new THREE.Vector3(0, 1, 0);
  function placeLink(l, a, b) {
    var d = b.clone().sub(a), len = d.length();
    l.mesh.visible = len > 1e-9;
    if (!l.mesh.visible) return;
    l.mesh.position.copy(a).addScaledVector(d, 0.5);
    l.mesh.quaternion.setFromUnitVectors(yAxis, d.divideScalar(len));
    l.mesh.scale.set(thickness / 2, len, thickness / 2);
  }
  // Convex hull (x-y) of the feet on the ground: the support polygon.
  function hull(points) {
    var p = points.slice().sort(function (u, v) { return u.x - v.x || u.y - v.y; });
    if (p.length < 3) return p;
    function cross(o, u, v) { return (u.x - o.x) * (v.y - o.y) - (u.y - o.y) * (v.x - o.x); }
    var lower = [], upper = [];
    p.forEach(function (q) { while (lower.length >= 2 && cross(lower[lower.length - 2], lower[lower.length - 1], q) <= 0) lower.pop(); lower.push(q); });
    p.slice().reverse().forEach(function (q) { while (upper.length >= 2 && cross(upper[upper.length - 2], upper[upper.length - 1], q) <= 0) upper.pop(); upper.push(q); });
    return lower.slice(0, -1).concat(upper.slice(0, -1));
  }

  var current = 0;
  function show(t) {
    var s = locate(t), i = s.i, w = s.w, k = Math.min(i + 1, nrows - 1);
    current = t;
    var O = [], ground = [];
    for (var f = 0; f < nf; ++f) { O.push(lerp(origin(i, f), origin(k, f), w)); joints[f].position.copy(O[f]); }
    var C = [];
    for (var c = 0; c < nc; ++c) C.push(lerp(contactAt(i, c), contactAt(k, c), w));
    links.forEach(function (l) {
      var a = l.from === null ? new THREE.Vector3() : l.from.frame !== undefined ? O[l.from.frame] : C[l.from.contact];
      var b = l.to.frame !== undefined ? O[l.to.frame] : C[l.to.contact];
      placeLink(l, a, b);
    });
    var onGround = 0.01 * size;
    for (var c5 = 0; c5 < nc; ++c5) { feet[c5].position.copy(C[c5]); if (Math.abs(C[c5].z) <= onGround) ground.push(C[c5]); }
    for (var p = 0; p < D.pinned.length; ++p) { feet[nc + p].position.set(0, 0, 0); ground.push(new THREE.Vector3()); }
    var h = hull(ground), xyz = [];
    h.forEach(function (q) { xyz.push(q.x, q.y, 0.001 * size); });
    polygon.geometry.setAttribute('position', new THREE.Float32BufferAttribute(xyz, 3));
    polygon.visible = h.length >= 2;
    for (var c6 = 0; c6 < arrows.length; ++c6) {
      var F = D.F[i], v = new THREE.Vector3(F[3 * c6], F[3 * c6 + 1], F[3 * c6 + 2]), n = v.length();
      arrows[c6].visible = n > 0;
      if (n > 0) { arrows[c6].position.copy(C[c6]); arrows[c6].setDirection(v.divideScalar(n)); arrows[c6].setLength(0.5 * size * n / D.F_max); }
    }
    slider.value = String(t);
    label.textContent = 't = ' + t.toFixed(3) + ' s';
  }

  var slider = document.getElementById('time'), label = document.getElementById('clock');
  var play = document.getElementById('play'), speed = document.getElementById('speed');
  slider.min = String(D.t[0]);
  slider.max = String(D.t[nrows - 1]);
  slider.step = String(nrows > 1 ? (D.t[nrows - 1] - D.t[0]) / Math.max(1000, nrows) : 1);
  var playing = false, last = null;
  slider.addEventListener('input', function () { show(parseFloat(slider.value)); });
  play.addEventListener('click', function () { playing = !playing; play.textContent = playing ? 'Pause' : 'Play'; last = null; });

  function resize() {
    var w = canvasHost.clientWidth || window.innerWidth, h = canvasHost.clientHeight || window.innerHeight;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  function frame(now) {
    if (playing) {
      if (last !== null) {
        var t = current + (now - last) / 1000 * parseFloat(speed.value);
        if (t > D.t[nrows - 1]) t = D.t[0];
        show(t);
      }
      last = now;
    }
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  show(D.t[0]);
  renderer.render(scene, camera);
  requestAnimationFrame(frame);

  // The hook tests read: the foot positions the page holds, and the slider driven as a user would.
  window.tripodynViewer = {
    footPosition: footPosition,
    contacts: D.contacts.slice(),
    times: function () { return D.t.slice(); },
    setTime: function (t) { slider.value = String(t); slider.dispatchEvent(new Event('input')); renderer.render(scene, camera); },
    shownFoot: function (name) { var c = D.contacts.indexOf(name); var p = feet[c].position; return [p.x, p.y, p.z]; },
    canvas: renderer.domElement
  };
  // #selftest: writes what a test checks into <pre id="selftest"> (read with chromium --dump-dom).
  if (location.hash === '#selftest') {
    var out = { ok: true, rows: nrows, feet: [] };
    var picks = [0, Math.floor(nrows / 2), nrows - 1];
    picks.forEach(function (row) {
      window.tripodynViewer.setTime(D.t[row]);
      D.contacts.forEach(function (name) {
        out.feet.push({ name: name, row: row, t: D.t[row], hook: footPosition(name, D.t[row]), shown: window.tripodynViewer.shownFoot(name) });
      });
    });
    var gl = renderer.getContext(), px = new Uint8Array(4 * 64 * 64), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    gl.readPixels(Math.floor(w / 2) - 32, Math.floor(h / 2) - 32, 64, 64, gl.RGBA, gl.UNSIGNED_BYTE, px);
    var colours = {};
    for (var q = 0; q < px.length; q += 4) colours[px[q] + ',' + px[q + 1] + ',' + px[q + 2]] = 1;
    out.distinct_colours = Object.keys(colours).length;
    document.getElementById('selftest').textContent = JSON.stringify(out);
  }
})();
)tripodyn_js";

}  // namespace tripodyn::viewer
