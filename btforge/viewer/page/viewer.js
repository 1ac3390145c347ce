// btforge episode viewer: the player, the tree, the literals and the timeline. The data is the
// JSON in <script id="btforge-data"> written by btforge/viewer/page.cpp (its format is described there).
// URL hash: #tick=N opens at tick N; &check writes a self-check (statuses, drawn poses, errors)
// into <pre id="btforge-check"> for the browser test (tests/viewer/browser_test.cpp), after
// &event=E / &select=N have clicked a timeline row / a node.
'use strict';

(function () {
  var data = JSON.parse(document.getElementById('btforge-data').textContent);
  var STATUS = ['idle', 'running', 'success', 'failure'];
  var KIND_LABEL = { sequence: '\u2192', fallback: '?', parallel: '\u21c9', sequence_memory: '\u2192*',
                     fallback_memory: '?*', condition: '', action: '' };
  var ticks = data.ticks || 0;
  var episode = data.mode === 'episode' && ticks > 0;
  var hash = {};
  location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
    if (!kv) return;
    var p = kv.split('=');
    hash[decodeURIComponent(p[0])] = p.length > 1 ? decodeURIComponent(p[1]) : '';
  });
  var COLLAPSE_DEPTH = hash.depth !== undefined ? parseInt(hash.depth, 10) : (data.collapse_depth || 4);

  function $(id) { return document.getElementById(id); }
  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }

  // ---- header ----
  $('title').textContent = data.title;
  if (episode) {
    var outcome = $('outcome');
    outcome.textContent = data.outcome + ' after ' + ticks + ' ticks' + (data.reason ? ': ' + data.reason : '');
    outcome.className = 'outcome ' + data.outcome;
  } else {
    $('player').style.display = 'none';
    $('timeline-panel').style.display = 'none';
    $('left').style.display = 'none';
    document.querySelector('main').classList.add('tree-only');
  }

  // ---- status replay ----
  // Statuses after tick t: the changes of t's tree version up to t, from all-Idle at the
  // version's first tick. Replayed forward from a cached point when going forward.
  var changes = data.changes || [];
  var versionStart = data.trees.map(function (v) { return v.from_tick; });
  function versionAt(t) {
    var v = 0;
    for (var i = 0; i < versionStart.length; ++i) if (versionStart[i] <= t) v = i;
    return v;
  }
  var cache = null;
  function statusesAt(t) {
    var v = versionAt(t);
    if (!cache || cache.version !== v || cache.tick > t) {
      var n = data.trees[v].nodes.length, s = new Array(n);
      for (var i = 0; i < n; ++i) s[i] = 0;
      cache = { version: v, tick: -1, index: 0, status: s };
    }
    while (cache.index < changes.length && changes[cache.index][0] <= t) {
      var c = changes[cache.index++];
      if (c[1] === v) cache.status[c[2]] = c[3];
    }
    cache.tick = t;
    return cache.status;
  }
  // Tick ranges "3-17, 40" in which node `node` of version v had a status other than Idle, and
  // those in which it was running.
  function tickRanges(v, node) {
    var first = versionStart[v], last = v + 1 < versionStart.length ? versionStart[v + 1] - 1 : ticks - 1;
    var status = 0, active = [], running = [], idx = 0;
    for (var t = first; t <= last; ++t) {
      while (idx < changes.length && changes[idx][0] <= t) {
        var c = changes[idx++];
        if (c[1] === v && c[2] === node) status = c[3];
      }
      if (status !== 0) active.push(t);
      if (status === 1) running.push(t);
    }
    function ranges(list) {
      var out = [];
      for (var i = 0; i < list.length;) {
        var j = i;
        while (j + 1 < list.length && list[j + 1] === list[j] + 1) ++j;
        out.push(i === j ? String(list[i]) : list[i] + '\u2013' + list[j]);
        i = j + 1;
      }
      return out.length ? out.join(', ') : 'none';
    }
    return { active: ranges(active), running: ranges(running), count: active.length };
  }

  // ---- tree ----
  var tree = { version: -1, nodes: null, els: [], lis: [], parents: [], more: [] };
  var selected = -1;
  function nodeLabel(n) {
    var kind = n[0];
    if (kind === 'parallel') return KIND_LABEL.parallel + ' ' + n[3];
    return KIND_LABEL[kind] ? KIND_LABEL[kind] : n[1];
  }
  function buildTree(v) {
    var nodes = data.trees[v].nodes;
    tree = { version: v, nodes: nodes, els: new Array(nodes.length), lis: new Array(nodes.length),
             parents: new Array(nodes.length), more: new Array(nodes.length), depth: new Array(nodes.length) };
    var root = el('ul');
    function build(i, depth, parent, into) {
      var n = nodes[i];
      var li = el('li');
      var control = n[0] !== 'condition' && n[0] !== 'action';
      var div = el('span', 'node ' + (control ? 'control' : n[0]));
      div.dataset.node = i;
      div.dataset.status = 'idle';
      var tw = el('span', 'tw', control ? '\u25be' : '');
      div.appendChild(tw);
      if (control) div.appendChild(el('span', 'kind', n[0].replace('_', ' ')));
      div.appendChild(el('span', 'label', nodeLabel(n)));
      if (!control) div.appendChild(el('span', 'kind', n[0] === 'action' ? '[A]' : '[C]'));
      var more = null;
      if (control) {
        more = el('span', 'more', '');
        div.appendChild(more);
      }
      li.appendChild(div);
      tree.els[i] = div; tree.lis[i] = li; tree.parents[i] = parent; tree.more[i] = more; tree.depth[i] = depth;
      if (control) {
        var ul = el('ul');
        for (var c = i + 1; c < i + n[2]; c += nodes[c][2]) build(c, depth + 1, i, ul);
        li.appendChild(ul);
        // COLLAPSE_DEPTH levels are shown (the root is level 1, as in show --depth for pictures).
        if (depth + 1 >= COLLAPSE_DEPTH) setCollapsed(i, true, li);
      }
      into.appendChild(li);
    }
    if (nodes.length) build(0, 0, -1, root);
    var box = $('tree');
    box.innerHTML = '';
    box.appendChild(root);
    $('tree-count').textContent = nodes.length + ' nodes' + (data.trees.length > 1 ? ', version ' + (v + 1) + ' of ' + data.trees.length : '');
  }
  function setCollapsed(i, collapsed, li) {
    li = li || tree.lis[i];
    li.classList.toggle('collapsed', collapsed);
    var tw = li.firstChild.firstChild;
    tw.textContent = collapsed ? '\u25b8' : '\u25be';
    var more = tree.more[i];
    if (more) more.textContent = collapsed ? '(+' + (tree.nodes[i][2] - 1) + ')' : '';
  }
  function expandTo(i) {
    for (var p = tree.parents[i]; p >= 0; p = tree.parents[p]) setCollapsed(p, false);
  }
  $('tree').addEventListener('click', function (e) {
    var div = e.target.closest('.node');
    if (!div) return;
    var i = parseInt(div.dataset.node, 10);
    var n = tree.nodes[i];
    if ((e.target.classList.contains('tw') || e.target.classList.contains('more')) && n[2] > 1) {
      setCollapsed(i, !tree.lis[i].classList.contains('collapsed'));
      return;
    }
    select(i);
  });
  $('tree').addEventListener('dblclick', function (e) {
    var div = e.target.closest('.node');
    if (!div) return;
    var i = parseInt(div.dataset.node, 10);
    if (tree.nodes[i][2] > 1) setCollapsed(i, !tree.lis[i].classList.contains('collapsed'));
  });
  $('expand-all').addEventListener('click', function () {
    for (var i = 0; i < tree.nodes.length; ++i) if (tree.nodes[i][2] > 1) setCollapsed(i, false);
  });
  $('collapse-all').addEventListener('click', function () {
    for (var i = 0; i < tree.nodes.length; ++i)
      if (tree.nodes[i][2] > 1) setCollapsed(i, tree.depth[i] + 1 >= COLLAPSE_DEPTH);
  });
  function select(i) {
    if (selected >= 0 && tree.els[selected]) tree.els[selected].classList.remove('selected');
    selected = i;
    tree.els[i].classList.add('selected');
    showDetails();
  }
  function showDetails() {
    var box = $('details');
    if (selected < 0) { box.textContent = 'Click a node for its ground name and the ticks it ran.'; return; }
    var n = tree.nodes[selected];
    box.innerHTML = '';
    var head = el('div');
    head.appendChild(el('span', 'name', n[0] === 'condition' || n[0] === 'action' ? n[1] : n[0].replace('_', ' ') + ' ' + nodeLabel(n)));
    head.appendChild(el('span', '', '  \u00b7 node ' + selected + ' (' + n[0] + (n[2] > 1 ? ', ' + n[2] + ' nodes in its subtree' : '') + ')'));
    box.appendChild(head);
    if (episode) {
      var r = tickRanges(tree.version, selected);
      box.appendChild(el('div', '', 'ticked in ' + r.count + ' tick(s): ' + r.active));
      box.appendChild(el('div', '', 'running in ticks: ' + r.running));
    }
  }

  // ---- search ----
  var matches = [], matchAt = -1;
  $('search').addEventListener('input', function () {
    var q = this.value.trim().toLowerCase();
    tree.els.forEach(function (e) { e.classList.remove('match'); });
    matches = [];
    matchAt = -1;
    if (q) {
      for (var i = 0; i < tree.nodes.length; ++i) {
        var n = tree.nodes[i];
        if ((n[1] || n[0]).toLowerCase().indexOf(q) >= 0) {
          matches.push(i);
          tree.els[i].classList.add('match');
          expandTo(i);
        }
      }
    }
    $('search-count').textContent = q ? matches.length + ' match' + (matches.length === 1 ? '' : 'es') : '';
    if (matches.length) { matchAt = 0; tree.els[matches[0]].scrollIntoView({ block: 'center' }); }
  });
  $('search').addEventListener('keydown', function (e) {
    if (e.key !== 'Enter' || !matches.length) return;
    matchAt = (matchAt + 1) % matches.length;
    tree.els[matches[matchAt]].scrollIntoView({ block: 'center' });
    select(matches[matchAt]);
  });

  // ---- literals ----
  var literalEls = [];
  var literalTrue = [];  // [tick] -> array of indices, dense
  if (episode) {
    var list = $('literal-list');
    var goal = {};
    (data.goal || []).forEach(function (g) { goal[g] = true; });
    data.literals.forEach(function (name, i) {
      var e = el('div', 'lit' + (goal[i] ? ' goal' : ''), name);
      e.dataset.literal = i;
      list.appendChild(e);
      literalEls.push(e);
    });
    var sparse = data.true_literals || [], k = 0, current = data.initial_true || [];
    for (var t = 0; t < ticks; ++t) {
      while (k < sparse.length && sparse[k][0] <= t) current = sparse[k++][1];
      literalTrue.push(current);
    }
    $('only-true').addEventListener('change', function () { showLiterals(currentTick()); });
  }
  function showLiterals(t) {
    var on = {};
    literalTrue[t].forEach(function (i) { on[i] = true; });
    var onlyTrue = $('only-true').checked;
    for (var i = 0; i < literalEls.length; ++i) {
      literalEls[i].classList.toggle('true', !!on[i]);
      literalEls[i].classList.toggle('hidden', onlyTrue && !on[i]);
    }
    $('literal-count').textContent = literalTrue[t].length + ' of ' + literalEls.length + ' true';
  }

  // ---- bodies (physics) ----
  var frames = null, view = null, initialFrame = null;
  function decodeFrames() {
    var n = data.scene.bricks.length;
    var current = { bricks: data.initial.bricks.slice(), gripper: data.initial.gripper };
    initialFrame = { bricks: current.bricks.slice(), gripper: current.gripper };
    var out = [], k = 0, sparse = data.frames;
    for (var t = 0; t < ticks; ++t) {
      if (k < sparse.length && sparse[k][0] === t) {
        var f = sparse[k++];
        var bricks = current.bricks.slice();
        f[1].forEach(function (b) { bricks[b[0]] = b.slice(1); });
        current = { bricks: bricks, gripper: f[2] || current.gripper };
      }
      out.push(current);
    }
    if (out.length && out[0].bricks.length !== n) throw new Error('frame with ' + out[0].bricks.length + ' bricks, scene has ' + n);
    return out;
  }
  if (episode && data.scene) {
    frames = decodeFrames();
    if (typeof THREE === 'undefined') throw new Error('three.js is missing from this page');
    view = new BtforgeScene3D($('view3d'), data.scene, initialFrame);
  } else if (episode) {
    $('view3d').style.display = 'none';
    $('left').classList.add('symbolic');
  }

  // ---- timeline ----
  var events = data.events || [];
  if (episode) {
    var bar = $('bar'), evbox = $('events');
    events.forEach(function (ev, i) {
      var m = el('div', 'mark k-' + ev[1]);
      m.style.left = (ticks > 1 ? 100 * ev[0] / (ticks - 1) : 0) + '%';
      m.title = 'tick ' + ev[0] + ': ' + ev[2];
      bar.appendChild(m);
      var row = el('div', 'event');
      row.dataset.tick = ev[0];
      row.appendChild(el('span', 't', 't ' + ev[0]));
      row.appendChild(el('span', 'chip k-' + ev[1], ev[1].replace('_', ' ')));
      row.appendChild(el('span', '', ev[2]));
      row.addEventListener('click', function () { pause(); goTo(ev[0]); });
      evbox.appendChild(row);
    });
    if (!events.length) evbox.appendChild(el('div', '', 'No events in this episode.'));
    $('event-count').textContent = events.length + ' event(s)';
    bar.addEventListener('click', function (e) {
      if (e.target.classList.contains('mark')) {
        var t = events[Array.prototype.indexOf.call(bar.querySelectorAll('.mark'), e.target)][0];
        pause(); goTo(t); return;
      }
      var r = bar.getBoundingClientRect();
      pause();
      goTo(Math.round((e.clientX - r.left) / r.width * (ticks - 1)));
    });
  }

  // ---- player ----
  var paused = {};
  (data.paused || []).forEach(function (t) { paused[t] = true; });
  var shown = -1, position = 0, playing = false, lastTime = 0, lastRunning = -1;
  // Scrolls the tree panel only (scrollIntoView would scroll the page too).
  function scrollIntoTree(e) {
    var box = $('tree'), top = e.offsetTop;  // #tree is positioned: offsets are within it
    if (top < box.scrollTop || top > box.scrollTop + box.clientHeight - 30) box.scrollTop = top - box.clientHeight / 3;
  }
  function currentTick() { return Math.max(0, Math.min(ticks - 1, Math.floor(position))); }
  function showTick(t, alpha) {
    if (view) {
      var a = frames[t], b = frames[Math.min(t + 1, ticks - 1)];
      view.show(a, b, alpha || 0);
      view.render();
    }
    if (t === shown) return;
    shown = t;
    var v = versionAt(t);
    if (v !== tree.version) { buildTree(v); selected = -1; }
    var s = statusesAt(t);
    var follow = $('follow').checked, running = -1;
    for (var i = 0; i < s.length; ++i) {
      var e = tree.els[i];
      var name = STATUS[s[i]];
      if (e.dataset.status !== name) e.dataset.status = name;
      var current = s[i] === 1 && tree.nodes[i][0] === 'action';
      e.classList.toggle('current', current);
      if (current && follow) { expandTo(i); running = i; }
    }
    // Scrolled to only when another action starts running, so reading elsewhere is not disturbed.
    if (running >= 0 && running !== lastRunning) scrollIntoTree(tree.els[running]);
    lastRunning = running;
    // A collapsed subtree says when something in it runs (one pass from the leaves up).
    var below = new Array(s.length);
    for (var j = s.length - 1; j >= 0; --j) {
      if (below[j] === undefined) below[j] = false;
      var p = tree.parents[j];
      if (p >= 0 && (s[j] === 1 || below[j])) below[p] = true;
      if (tree.more[j]) tree.more[j].classList.toggle('has-running', below[j]);
    }
    showLiterals(t);
    $('slider').value = t;
    $('ticklabel').textContent = 'tick ' + t + ' / ' + (ticks - 1) + ' \u00b7 ' + (t * data.tick_seconds).toFixed(1) + ' s';
    $('paused-note').textContent = paused[t] ? 'tree not ticked: it waits while the world settles' : '';
    var rows = $('events').children;
    for (var r = 0; r < rows.length; ++r) if (rows[r].dataset.tick !== undefined)
      rows[r].classList.toggle('past', parseInt(rows[r].dataset.tick, 10) > t);
    $('cursor').style.left = (ticks > 1 ? 100 * t / (ticks - 1) : 0) + '%';
    if (selected >= 0) showDetails();
  }
  function goTo(t) {
    position = Math.max(0, Math.min(ticks - 1, t));
    showTick(Math.floor(position), 0);
  }
  function frame(now) {
    if (!playing) return;
    var dt = lastTime ? (now - lastTime) / 1000 : 0;
    lastTime = now;
    position += dt * parseFloat($('speed').value) / data.tick_seconds;
    if (position >= ticks - 1) { position = ticks - 1; pause(); }
    var t = Math.floor(position);
    showTick(t, position - t);
    if (playing) requestAnimationFrame(frame);
  }
  function play() {
    if (position >= ticks - 1) position = 0;
    playing = true; lastTime = 0;
    $('play').textContent = '\u275a\u275a';
    requestAnimationFrame(frame);
  }
  function pause() { playing = false; $('play').textContent = '\u25b6'; }
  if (episode) {
    $('slider').max = ticks - 1;
    $('slider').addEventListener('input', function () { pause(); goTo(parseInt(this.value, 10)); });
    $('play').addEventListener('click', function () { if (playing) pause(); else play(); });
    $('prev').addEventListener('click', function () { pause(); goTo(currentTick() - 1); });
    $('next').addEventListener('click', function () { pause(); goTo(currentTick() + 1); });
    document.addEventListener('keydown', function (e) {
      // The slider, the search box and the speed menu handle their own keys.
      if (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' || e.target.tagName === 'SELECT') return;
      if (e.key === ' ') { e.preventDefault(); if (playing) pause(); else play(); }
      if (e.key === 'ArrowRight') { pause(); goTo(currentTick() + 1); }
      if (e.key === 'ArrowLeft') { pause(); goTo(currentTick() - 1); }
    });
    goTo(hash.tick !== undefined ? parseInt(hash.tick, 10) : 0);
  } else {
    buildTree(0);
  }
  showDetails();

  // ---- self-check for tests ----
  // &event=E clicks the E-th timeline row, &select=N clicks node N, as a user would.
  if (hash.event !== undefined) $('events').querySelectorAll('.event')[parseInt(hash.event, 10)].click();
  if (hash.select !== undefined) tree.els[parseInt(hash.select, 10)].click();
  if (hash.search !== undefined) {
    $('search').value = hash.search;
    $('search').dispatchEvent(new Event('input'));
  }
  if (hash.check !== undefined) {
    var check = { tick: episode ? currentTick() : -1, version: tree.version, statuses: [], current: [],
                  paused_note: $('paused-note').textContent,
                  literals_true: [], nodes: tree.els.length };
    tree.els.forEach(function (e, i) {
      check.statuses.push(e.dataset.status);
      if (e.classList.contains('current')) check.current.push(i);
    });
    literalEls.forEach(function (e) { if (e.classList.contains('true')) check.literals_true.push(e.textContent); });
    if (view) {
      var probe = view.probe();
      check.bricks = probe.bricks;
      check.gripper = probe.gripper;
      var gl = view.renderer.getContext();
      check.webgl = !!gl && !gl.isContextLost();
    }
    check.events = $('events').querySelectorAll('.event').length;
    check.details = $('details').textContent;
    check.collapsed = $('tree').querySelectorAll('li.collapsed').length;
    check.matches = matches.length;
    // A match inside a collapsed subtree would not be seen: offsetParent is null when hidden.
    check.hidden_matches = matches.filter(function (i) { return tree.els[i].offsetParent === null; }).length;
    check.errors = window.btforgeErrors.slice();
    var pre = el('pre', '', JSON.stringify(check));
    pre.id = 'btforge-check';
    document.body.appendChild(pre);
  }
})();
