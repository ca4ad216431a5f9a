// What is drawn over the bodies: probe points as markers, contact normals as arrows, and
// the text and replay controls.  All of it is hidden with ?ui=0.
import * as THREE from 'three';

export class Markers {
  constructor(scene, description, radius) {
    this.size = radius;
    this.probes = description.probes.map(() => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.012 * radius, 16, 12),
                               new THREE.MeshBasicMaterial({ color: new THREE.Color(1, 0.85, 0.1) }));
      scene.add(m);
      return m;
    });
    this.scene = scene;
    this.arrows = [];
  }

  setVisible(v) {
    this.visible = v;
    for (const m of this.probes) m.visible = v;
    for (const a of this.arrows) a.visible = v && a.used;
  }

  update(pose) {
    pose.probes.forEach((p, i) => this.probes[i]?.position.set(p[0], p[1], p[2]));
    while (this.arrows.length < pose.contacts.length) {
      const a = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), new THREE.Vector3(), 0.15 * this.size,
                                      new THREE.Color(1, 0.2, 0.2), 0.04 * this.size, 0.02 * this.size);
      this.scene.add(a);
      this.arrows.push(a);
    }
    this.arrows.forEach((a, i) => {
      const c = pose.contacts[i];
      a.used = !!c;
      a.visible = a.used && this.visible !== false;
      if (!c) return;
      a.position.set(...c.point);
      a.setDirection(new THREE.Vector3(...c.normal).normalize());
    });
  }
}

const $ = (id) => document.getElementById(id);

export function showText(description, pose, drawn) {
  $('title').textContent = `${description.system} (${description.mode})`;
  $('time').textContent = `t = ${pose.t.toFixed(3)} s`;
  const rtf = pose.realTimeFactor;
  $('rtf').textContent = Number.isFinite(rtf) ? `· ${rtf >= 10 ? rtf.toFixed(0) : rtf.toFixed(2)}× real time` : '';
  $('counter').textContent = description.mode === 'live' ? `${drawn} poses drawn · ${pose.states} states` : '';
}

export function showStatus(text) { $('status').textContent = text; }

// Play, pause, speed and a time slider; `seek(t)` is called with the time to show.
export class ReplayControls {
  constructor(begin, end, seek) {
    this.begin = begin; this.end = end; this.seek = seek;
    this.playing = false; this.t = begin; this.speed = 1;
    $('replay').hidden = false;
    const slider = $('slider');
    slider.min = begin; slider.max = end; slider.value = begin;
    slider.addEventListener('input', () => { this.t = Number(slider.value); this.seek(this.t); });
    $('speed').addEventListener('change', () => { this.speed = Number($('speed').value); });
    $('play').addEventListener('click', () => this.toggle());
  }

  toggle() {
    if (!this.playing && this.t >= this.end) this.t = this.begin;
    this.playing = !this.playing;
    $('play').textContent = this.playing ? 'pause' : 'play';
    this.last = undefined;
  }

  // Called every animation frame: advances the clock while playing.
  frame(now) {
    if (!this.playing) { this.last = now; return; }
    const dt = this.last === undefined ? 0 : (now - this.last) / 1000;
    this.last = now;
    this.t = Math.min(this.t + dt * this.speed, this.end);
    $('slider').value = this.t;
    this.seek(this.t);
    if (this.t >= this.end) this.toggle();
  }

  show(t) { this.t = t; $('slider').value = t; }
}
