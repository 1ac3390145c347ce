// btforge episode viewer: the 3D scene (three.js r111, global THREE, THREE.OrbitControls).
// Scene units are millimetres, z up, as in the physics world (which works in metres).
'use strict';

var BtforgeScene3D = (function () {
  var NAMED = {
    red: 0xd0312d, green: 0x2e9e44, blue: 0x1f5fbf, yellow: 0xf2c500, orange: 0xf07f13, purple: 0x7d3c98,
    violet: 0x7d3c98, pink: 0xe86aa6, cyan: 0x17becf, white: 0xf2f2f2, black: 0x333333, brown: 0x8b5a2b,
    grey: 0x8a8a8a, gray: 0x8a8a8a, lime: 0x9bd11e, magenta: 0xc2185b, navy: 0x23395d, teal: 0x138d90
  };
  var PALETTE = [0xd0312d, 0x2e9e44, 0x1f5fbf, 0xf2c500, 0xf07f13, 0x7d3c98, 0x17becf, 0xe86aa6, 0x8b5a2b,
                 0x9bd11e, 0x23395d, 0x8a8a8a];

  // The colour a brick's name names ("red", "red2", "big_blue", "dark-green": its first colour
  // word), else null. Whole words only: "shredder" and "greenhouse" name no colour.
  function namedColour(name) {
    var words = name.toLowerCase().split(/[_\-0-9]+/);
    for (var w = 0; w < words.length; ++w)
      if (Object.prototype.hasOwnProperty.call(NAMED, words[w])) return NAMED[words[w]];
    return null;
  }

  // Each brick's colour: the one its name names; the others, in order, the palette's colours no
  // brick has yet (a `junk` drawn red beside a brick named `red` could not be told from it), and
  // by index once the palette runs out.
  function brickColours(names) {
    var colours = names.map(namedColour);
    var taken = colours.filter(function (c) { return c !== null; });
    var next = 0;
    for (var i = 0; i < names.length; ++i) {
      if (colours[i] !== null) continue;
      while (next < PALETTE.length && taken.indexOf(PALETTE[next]) >= 0) ++next;
      colours[i] = next < PALETTE.length ? PALETTE[next] : PALETTE[i % PALETTE.length];
      taken.push(colours[i]);
    }
    return colours;
  }

  // A text label as a sprite; the canvas is a power of two so WebGL1 mipmaps it without warning.
  function label(text, colour) {
    var canvas = document.createElement('canvas');
    canvas.width = 256; canvas.height = 64;
    var ctx = canvas.getContext('2d');
    ctx.font = 'bold 34px sans-serif';
    ctx.fillStyle = colour || '#333';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(text, 128, 32);
    var texture = new THREE.CanvasTexture(canvas);
    var sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, transparent: true, depthWrite: false }));
    sprite.scale.set(64, 16, 1);
    return sprite;
  }

  function Scene3D(container, scene, initial) {
    var mm = 1000;
    this.container = container;
    this.sizeMm = scene.brick_size.map(function (v) { return v * mm; });
    var sx = this.sizeMm[0], sy = this.sizeMm[1], sz = this.sizeMm[2];
    var tableZ = scene.table_height * mm;

    var renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xdfe6ee);
    container.appendChild(renderer.domElement);
    this.renderer = renderer;

    var world = new THREE.Scene();
    this.world = world;
    world.add(new THREE.AmbientLight(0xffffff, 0.55));
    var sun = new THREE.DirectionalLight(0xffffff, 0.65);
    sun.position.set(150, -250, 500);
    world.add(sun);

    // Centre the view on the bricks and spots.
    var xs = [], ys = [];
    initial.bricks.forEach(function (p) { xs.push(p[0] * mm); ys.push(p[1] * mm); });
    scene.spots.forEach(function (s) { xs.push(s.x * mm); ys.push(s.y * mm); });
    var cx = xs.length ? (Math.min.apply(null, xs) + Math.max.apply(null, xs)) / 2 : 0;
    var cy = ys.length ? (Math.min.apply(null, ys) + Math.max.apply(null, ys)) / 2 : 0;
    var span = xs.length ? Math.max(Math.max.apply(null, xs) - Math.min.apply(null, xs),
                                    Math.max.apply(null, ys) - Math.min.apply(null, ys)) : 200;
    span = Math.max(span + 4 * sx, 150);

    var table = new THREE.Mesh(new THREE.PlaneGeometry(span * 1.8, span * 1.8),
                               new THREE.MeshLambertMaterial({ color: 0xcaa472 }));
    table.position.set(cx, cy, tableZ);
    world.add(table);
    var grid = new THREE.GridHelper(span * 1.8, 18, 0xa8844f, 0xb89260);
    grid.rotation.x = Math.PI / 2;
    grid.position.set(cx, cy, tableZ + 0.05);
    world.add(grid);

    scene.spots.forEach(function (s) {
      var spot = new THREE.Mesh(new THREE.PlaneGeometry(sx + 8, sy + 8),
                                new THREE.MeshLambertMaterial({ color: 0xf5f5f0 }));
      spot.position.set(s.x * mm, s.y * mm, tableZ + 0.1);
      spot.rotation.z = s.yaw;
      world.add(spot);
      var tag = label(s.name, '#444');
      tag.position.set(s.x * mm, s.y * mm - sy * 1.1, tableZ + 4);
      world.add(tag);
    });

    // Bricks: a box of the brick's own size with Duplo studs on top. The scene-wide brick is a 2x2,
    // so half its footprint is the stud pitch, and a 2x4 gets eight studs, a 1x2 two.
    this.bricks = [];
    this.colours = [];
    this.brickSizesMm = [];
    var pitch = Math.min(sx, sy) / 2;
    var studHeight = sz * 0.18;
    var stud = new THREE.CylinderGeometry(pitch * 0.3, pitch * 0.3, studHeight, 20);
    var boxes = {};
    var colours = brickColours(scene.bricks);
    for (var i = 0; i < scene.bricks.length; ++i) {
      var own = (scene.brick_sizes && scene.brick_sizes[i]) || scene.brick_size;
      var size = own.map(function (v) { return v * mm; });
      this.brickSizesMm.push(size);
      var key = size.join(' ');
      if (!boxes[key]) boxes[key] = new THREE.BoxGeometry(size[0], size[1], size[2]);
      var colour = colours[i];
      this.colours.push(colour);
      var material = new THREE.MeshLambertMaterial({ color: colour });
      var group = new THREE.Group();
      group.name = scene.bricks[i];
      group.add(new THREE.Mesh(boxes[key], material));
      var nx = Math.max(1, Math.round(size[0] / pitch)), ny = Math.max(1, Math.round(size[1] / pitch));
      for (var a = 0; a < nx; ++a)
        for (var b = 0; b < ny; ++b) {
          var s = new THREE.Mesh(stud, material);
          s.rotation.x = Math.PI / 2;  // cylinders stand along y in three.js
          s.position.set((a - (nx - 1) / 2) * size[0] / nx, (b - (ny - 1) / 2) * size[1] / ny,
                         size[2] / 2 + studHeight / 2);
          group.add(s);
        }
      world.add(group);
      this.bricks.push(group);
    }

    // Gripper: a carriage above the grasp point and two fingers either side of it along the
    // wrist's x axis; closed fingers touch a held brick's sides.
    var dark = new THREE.MeshLambertMaterial({ color: 0x4a4f57 });
    var metal = new THREE.MeshLambertMaterial({ color: 0x9aa3ad });
    this.gripper = new THREE.Group();
    var carriage = new THREE.Mesh(new THREE.BoxGeometry(sx + 26, 14, 12), dark);
    carriage.position.set(0, 0, sz / 2 + 22);
    this.gripper.add(carriage);
    var rod = new THREE.Mesh(new THREE.CylinderGeometry(4, 4, 120, 12), metal);
    rod.rotation.x = Math.PI / 2;
    rod.position.set(0, 0, sz / 2 + 28 + 60);
    this.gripper.add(rod);
    this.fingers = [];
    for (var f = -1; f <= 1; f += 2) {
      var finger = new THREE.Mesh(new THREE.BoxGeometry(4, 14, sz / 2 + 22), metal);
      finger.userData.side = f;
      this.gripper.add(finger);
      this.fingers.push(finger);
    }
    world.add(this.gripper);

    var camera = new THREE.PerspectiveCamera(40, 1, 1, 20000);
    camera.up.set(0, 0, 1);
    camera.position.set(cx + span * 0.55, cy - span * 1.05, tableZ + span * 0.75);
    this.camera = camera;
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.target.set(cx, cy, tableZ + sz);
    controls.update();
    var self = this;
    controls.addEventListener('change', function () { self.render(); });
    this.controls = controls;
    this.resize();
    window.addEventListener('resize', function () { self.resize(); self.render(); });
  }

  Scene3D.prototype.resize = function () {
    var w = Math.max(this.container.clientWidth, 50), h = Math.max(this.container.clientHeight, 50);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  };

  var qa = new THREE.Quaternion(), qb = new THREE.Quaternion(), axis = new THREE.Vector3();
  // Shows the bodies between frame a and frame b (alpha 0: a exactly).
  Scene3D.prototype.show = function (a, b, alpha) {
    var mm = 1000;
    for (var i = 0; i < this.bricks.length; ++i) {
      var pa = a.bricks[i], pb = b.bricks[i];
      var g = this.bricks[i];
      g.position.set((pa[0] + (pb[0] - pa[0]) * alpha) * mm, (pa[1] + (pb[1] - pa[1]) * alpha) * mm,
                     (pa[2] + (pb[2] - pa[2]) * alpha) * mm);
      // Recorded as w, x, y, z; three.js takes x, y, z, w.
      qa.set(pa[4], pa[5], pa[6], pa[3]);
      qb.set(pb[4], pb[5], pb[6], pb[3]);
      if (alpha > 0) THREE.Quaternion.slerp(qa, qb, g.quaternion, alpha); else g.quaternion.copy(qa);
    }
    var ga = a.gripper, gb = b.gripper;
    this.gripper.position.set((ga[0] + (gb[0] - ga[0]) * alpha) * mm, (ga[1] + (gb[1] - ga[1]) * alpha) * mm,
                              (ga[2] + (gb[2] - ga[2]) * alpha) * mm);
    this.gripper.rotation.set(0, 0, ga[3] + (gb[3] - ga[3]) * alpha);
    var held = (alpha < 0.5 ? ga : gb)[4];
    var closed = held >= 0;
    var sz = this.sizeMm[2];
    // The fingers close on the held brick's sides: its half extent along the wrist's x axis,
    // whichever of its axes (a 2x4 is gripped across or along) lies there.
    var half = this.sizeMm[0] / 2;
    if (closed && held < this.bricks.length) {
      var yaw = this.gripper.rotation.z, q = this.bricks[held].quaternion, size = this.brickSizesMm[held];
      half = 0;
      for (var k = 0; k < 3; ++k) {
        axis.set(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0).applyQuaternion(q);
        half += Math.abs(axis.x * Math.cos(yaw) + axis.y * Math.sin(yaw)) * size[k] / 2;
      }
    }
    for (var f = 0; f < this.fingers.length; ++f) {
      var finger = this.fingers[f];
      finger.position.set(finger.userData.side * (half + 2 + (closed ? 0 : 9)), 0, sz / 4 + 5);  // from under the carriage down to 6 mm below the grasp point
    }
  };

  Scene3D.prototype.render = function () {
    this.renderer.render(this.world, this.camera);
  };

  // For the page's self-check: each brick's drawn pose (metres, w x y z), the size of its box and
  // the z range it covers (metres, read back from the mesh), its studs, and the colour of the
  // pixel at its projected centre, read back from the canvas.
  Scene3D.prototype.probe = function () {
    this.render();
    var gl = this.renderer.getContext();
    var canvas = this.renderer.domElement;
    var out = [];
    var v = new THREE.Vector3();
    for (var i = 0; i < this.bricks.length; ++i) {
      var g = this.bricks[i];
      g.updateMatrixWorld(true);
      g.getWorldPosition(v);
      var pos = [v.x / 1000, v.y / 1000, v.z / 1000];
      var body = g.children[0];
      body.geometry.computeBoundingBox();
      var local = body.geometry.boundingBox.getSize(new THREE.Vector3());
      var drawn = new THREE.Box3().setFromObject(body);
      v.project(this.camera);
      var px = Math.round((v.x + 1) / 2 * gl.drawingBufferWidth);
      var py = Math.round((v.y + 1) / 2 * gl.drawingBufferHeight);
      var pixel = new Uint8Array(4);
      if (px >= 0 && py >= 0 && px < gl.drawingBufferWidth && py < gl.drawingBufferHeight)
        gl.readPixels(px, py, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      var c = this.colours[i];
      out.push({ name: g.name, position: pos,
                 quaternion: [g.quaternion.w, g.quaternion.x, g.quaternion.y, g.quaternion.z],
                 box: [local.x / 1000, local.y / 1000, local.z / 1000],
                 z_range: [drawn.min.z / 1000, drawn.max.z / 1000], studs: g.children.length - 1,
                 pixel: [pixel[0], pixel[1], pixel[2]], colour: [(c >> 16) & 255, (c >> 8) & 255, c & 255],
                 on_canvas: px >= 0 && py >= 0 && px < canvas.width && py < canvas.height });
    }
    var gp = new THREE.Vector3();
    this.gripper.getWorldPosition(gp);
    return { bricks: out, gripper: [gp.x / 1000, gp.y / 1000, gp.z / 1000] };
  };

  return Scene3D;
})();
