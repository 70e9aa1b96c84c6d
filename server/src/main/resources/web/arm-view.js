// SPDX-License-Identifier: GPL-3.0-or-later
// Drawing of the Mark II arm (paper, section 3.B) from a command's angles, in side and top view,
// and the trace of the hand's path. Pure geometry in armPose(); the rest only paints canvases.
'use strict';

const MARK_II = Object.freeze({
  baseWidthCm: 16, baseHeightCm: 11, lowerArmCm: 40, upperArmCm: 20, clawCm: 6,
});

// The claw's fingers at g = 180 (fully open) stand this far off the wrist's axis; at g = 0 they
// touch. The SG90 claw of the paper opens about this wide.
const CLAW_OPEN_MAX_RAD = 50 * Math.PI / 180;
// Wrist and claw of a three-angle command: where the firmware holds them until told (its safe
// angle); the drawing shows them faded, as not commanded by this line.
const UNSET_DEG = 90;

// Joint convention of the drawing (docs/protocol.md, "WebSocket (web app)"): xDeg turns the base,
// 90 = straight ahead, more = to the right seen from above; yDeg is the lower arm's elevation
// above horizontal, 90 = upright; zDeg is the elbow's inner angle between lower and upper arm,
// 180 = straight on, 90 = square; wDeg rolls the claw about the upper arm's axis, 90 = its
// fingers open in the arm's own vertical plane, 0 and 180 = across it; gDeg opens the claw,
// 0 = closed, 180 = fully open. wDeg and gDeg may be undefined (the paper's (x,y,z)).
function armPose(xDeg, yDeg, zDeg, wDeg, gDeg) {
  const rad = Math.PI / 180;
  const wristSet = wDeg !== undefined && gDeg !== undefined;
  const rollRad = ((wristSet ? wDeg : UNSET_DEG) - 90) * rad;
  const clawOpenRad = (wristSet ? gDeg : UNSET_DEG) / 180 * CLAW_OPEN_MAX_RAD;
  const baseYawRad = (xDeg - 90) * rad;
  const lowerElevRad = yDeg * rad;
  const upperElevRad = (yDeg + zDeg - 180) * rad;
  const shoulder = { reachCm: 0, heightCm: MARK_II.baseHeightCm };
  const elbow = {
    reachCm: shoulder.reachCm + MARK_II.lowerArmCm * Math.cos(lowerElevRad),
    heightCm: shoulder.heightCm + MARK_II.lowerArmCm * Math.sin(lowerElevRad),
  };
  const wrist = {
    reachCm: elbow.reachCm + MARK_II.upperArmCm * Math.cos(upperElevRad),
    heightCm: elbow.heightCm + MARK_II.upperArmCm * Math.sin(upperElevRad),
  };
  return { baseYawRad, upperElevRad, shoulder, elbow, wrist, rollRad, clawOpenRad, wristSet };
}

// The claw's two fingers as a view sees them: each leaves the wrist `openRad` off the axis, in
// the plane the roll turned it to; `across` is how much of that plane's width this view sees
// (cos of the roll in the side view, sin in the top view).
function fingerDirs(axisRad, openRad, across) {
  return [-1, 1].map((side) => {
    const along = Math.cos(openRad);
    const off = side * Math.sin(openRad) * across;
    return Math.atan2(Math.sin(axisRad) * along + Math.cos(axisRad) * off,
      Math.cos(axisRad) * along - Math.sin(axisRad) * off);
  });
}

function cssColor(name) {
  return getComputedStyle(document.documentElement).getPropertyValue(name).trim();
}

function clear(ctx) {
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height);
}

function label(ctx, text, x, y) {
  ctx.fillStyle = cssColor('--muted');
  ctx.font = '12px system-ui, sans-serif';
  ctx.fillText(text, x, y);
}

function segment(ctx, a, b, widthPx, color) {
  ctx.strokeStyle = color;
  ctx.lineWidth = widthPx;
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(a[0], a[1]);
  ctx.lineTo(b[0], b[1]);
  ctx.stroke();
}

function joint(ctx, p, radiusPx) {
  ctx.fillStyle = cssColor('--ink');
  ctx.beginPath();
  ctx.arc(p[0], p[1], radiusPx, 0, 2 * Math.PI);
  ctx.fill();
}

// The wrist and a two-finger claw at `tip`, pointing along `dirRad` (canvas angle), opened and
// rolled as `pose` says and seen `across` wide (fingerDirs).
function claw(ctx, tip, dirRad, lengthPx, pose, across) {
  ctx.globalAlpha = pose.wristSet ? 1 : 0.4;
  for (const a of fingerDirs(dirRad, pose.clawOpenRad, across)) {
    segment(ctx, tip, [tip[0] + lengthPx * Math.cos(a), tip[1] + lengthPx * Math.sin(a)], 3, cssColor('--accent'));
  }
  joint(ctx, tip, 3);
  ctx.globalAlpha = 1;
}

// Side view: the arm's own vertical plane, reach to the right, height up; -65..65 cm by -25..75 cm.
function drawSide(canvas, cmd) {
  const ctx = canvas.getContext('2d');
  clear(ctx);
  const scale = Math.min(canvas.width / 130, canvas.height / 100);
  const ox = canvas.width / 2;
  const oy = canvas.height - 25 * scale;
  const px = (p) => [ox + p.reachCm * scale, oy - p.heightCm * scale];
  ctx.strokeStyle = cssColor('--line');
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(0, oy);
  ctx.lineTo(canvas.width, oy);
  ctx.stroke();
  ctx.fillStyle = cssColor('--muted');
  ctx.fillRect(ox - MARK_II.baseWidthCm / 2 * scale, oy - MARK_II.baseHeightCm * scale,
    MARK_II.baseWidthCm * scale, MARK_II.baseHeightCm * scale);
  label(ctx, 'side', 6, 14);
  if (!cmd) {
    return;
  }
  const pose = armPose(cmd.x, cmd.y, cmd.z, cmd.w, cmd.g);
  const s = px(pose.shoulder);
  const e = px(pose.elbow);
  const w = px(pose.wrist);
  segment(ctx, s, e, 8, cssColor('--arm'));
  segment(ctx, e, w, 6, cssColor('--arm'));
  joint(ctx, s, 5);
  joint(ctx, e, 4);
  claw(ctx, w, -pose.upperElevRad, MARK_II.clawCm * scale, pose, Math.cos(pose.rollRad));
}

// Top view: from above, the base at the centre, straight ahead (x = 90) upwards.
function drawTop(canvas, cmd) {
  const ctx = canvas.getContext('2d');
  clear(ctx);
  const scale = Math.min(canvas.width / 130, canvas.height / 70);
  const ox = canvas.width / 2;
  const oy = canvas.height - 5 * scale;
  ctx.strokeStyle = cssColor('--line');
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.arc(ox, oy, 60 * scale, Math.PI, 2 * Math.PI);
  ctx.stroke();
  ctx.fillStyle = cssColor('--muted');
  ctx.fillRect(ox - MARK_II.baseWidthCm / 2 * scale, oy - MARK_II.baseWidthCm / 2 * scale,
    MARK_II.baseWidthCm * scale, MARK_II.baseWidthCm * scale);
  label(ctx, 'top', 6, 14);
  if (!cmd) {
    return;
  }
  const pose = armPose(cmd.x, cmd.y, cmd.z, cmd.w, cmd.g);
  // Ahead is up on the canvas; a larger base angle turns the arm to the right, as the hand moving
  // right raises the base angle (the client's controller, docs/fuzzy.md).
  const dir = -Math.PI / 2 + pose.baseYawRad;
  const at = (reachCm) => [ox + reachCm * scale * Math.cos(dir), oy + reachCm * scale * Math.sin(dir)];
  const e = at(pose.elbow.reachCm);
  const w = at(pose.wrist.reachCm);
  segment(ctx, [ox, oy], e, 8, cssColor('--arm'));
  segment(ctx, e, w, 6, cssColor('--arm'));
  joint(ctx, [ox, oy], 5);
  joint(ctx, e, 4);
  const reachDir = pose.wrist.reachCm >= pose.elbow.reachCm ? dir : dir + Math.PI;
  claw(ctx, w, reachDir, MARK_II.clawCm * scale, pose, Math.sin(pose.rollRad));
}

// The hand's path as the source reports it: base angle across, shoulder angle up, newest brightest.
function drawTrace(canvas, points) {
  const ctx = canvas.getContext('2d');
  clear(ctx);
  label(ctx, 'base 0..180° →, shoulder ↑', 6, 14);
  if (points.length < 2) {
    return;
  }
  const px = (p) => [8 + p.x / 180 * (canvas.width - 16), canvas.height - 6 - p.y / 180 * (canvas.height - 24)];
  ctx.lineWidth = 2;
  ctx.strokeStyle = cssColor('--arm');
  for (let i = 1; i < points.length; i++) {
    ctx.globalAlpha = 0.15 + 0.85 * i / points.length;
    segment(ctx, px(points[i - 1]), px(points[i]), 2, cssColor('--arm'));
  }
  ctx.globalAlpha = 1;
  const last = px(points[points.length - 1]);
  ctx.fillStyle = '#d11';
  ctx.beginPath();
  ctx.arc(last[0], last[1], 4, 0, 2 * Math.PI);
  ctx.fill();
}

window.ArmView = Object.freeze({ MARK_II, armPose, fingerDirs, drawSide, drawTop, drawTrace });
