// Replays what polar2d's canvas painter sent over ipycanvas' wire, on plain <canvas>es.
//
// Each message is what ipycanvas' CanvasManagerModel receives: buffer 0 holds the JSON
// commands (one, or a batch under hold_canvas), the other buffers the arrays that the
// commands name by index. processCommand and the drawing helpers below follow
// ipycanvas 0.14's front end (CanvasManagerModel.processCommand, CanvasModel), for
// the commands the painter uses. polar2dReplay returns the layers laid over each
// other (layer 0 first), as the MultiCanvas shows them, as a PNG data URL.
"use strict";

function p2Bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

function p2Typed(meta, bytes) {
  const b = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  switch (meta.dtype) {
    case "int8": return new Int8Array(b);
    case "uint8": return new Uint8Array(b);
    case "int16": return new Int16Array(b);
    case "uint16": return new Uint16Array(b);
    case "int32": return new Int32Array(b);
    case "uint32": return new Uint32Array(b);
    case "float32": return new Float32Array(b);
    case "float64": return new Float64Array(b);
    default: throw new Error("Unknown dtype " + meta.dtype);
  }
}

// an argument: a scalar (the same for every item) or an array sent as a buffer
function p2Arg(a, buffers) {
  if (a === null || ["boolean", "number", "string"].includes(typeof a)) {
    return { length: Infinity, get: () => a };
  }
  if (a.idx !== undefined) {
    const v = p2Typed(a, buffers[a.idx]);
    return { length: v.length, get: (i) => v[i] };
  }
  throw new Error("Could not process argument " + JSON.stringify(a));
}

// Replay `messages` (a list of {content, buffers}) on `canvases` ({"IPY_MODEL_..": canvas}).
async function p2Run(data, messages, canvases, images) {
  let ctx = null;
  const path = (args, buffers, close) => {
    const p = p2Arg(args[0], buffers);
    ctx.beginPath();
    ctx.moveTo(p.get(0), p.get(1));
    for (let i = 2; i < p.length; i += 2) ctx.lineTo(p.get(i), p.get(i + 1));
    if (close) ctx.closePath();
  };
  const circles = (args, buffers, fill) => {
    const [x, y, r] = args.map((a) => p2Arg(a, buffers));
    const n = Math.min(x.length, y.length, r.length);
    for (let i = 0; i < n; i++) {
      ctx.beginPath();
      ctx.arc(x.get(i), y.get(i), r.get(i), 0, 2 * Math.PI);
      fill ? ctx.fill() : ctx.stroke();
      ctx.closePath();
    }
  };
  async function processCommand(cmd, buffers) {
    if (Array.isArray(cmd) && Array.isArray(cmd[0])) {
      let rest = buffers;
      for (const c of cmd) {
        let mine = [];
        if (c[2]) { mine = rest.slice(0, c[2]); rest = rest.slice(c[2]); }
        await processCommand(c, mine);
      }
      return;
    }
    const name = data.names[cmd[0]];
    const args = cmd[1];
    switch (name) {
      case "switchCanvas": ctx = canvases[args[0]].getContext("2d"); break;
      case "set": ctx[data.attrs[args[0]]] = args[1]; break;
      case "clear": ctx.clearRect(0, 0, ctx.canvas.width, ctx.canvas.height); break;
      case "drawImage": {  // a picture (an Image widget) or another canvas (a decoded one)
        const src = images[args[0]] || canvases[args[0]];
        if (args[3] === undefined || args[3] === null) ctx.drawImage(src, args[1], args[2]);
        else ctx.drawImage(src, args[1], args[2], args[3], args[4]);
        break;
      }
      case "fillPolygon": path(args, buffers, true); ctx.fill(); break;
      case "strokePolygon": path(args, buffers, true); ctx.stroke(); break;
      case "strokeLines": path(args, buffers, false); ctx.stroke(); ctx.closePath(); break;
      case "fillCircles": circles(args, buffers, true); break;
      case "strokeCircles": circles(args, buffers, false); break;
      case "save": case "restore": case "beginPath": case "rect": case "clip":
      case "fillText": case "setLineDash":
        ctx[name](...args); break;
      default: throw new Error("the replay does not know " + name);
    }
  }
  for (const m of messages) {
    const buffers = m.buffers.map(p2Bytes);
    const json = new TextDecoder("utf-8").decode(p2Typed(m.content, buffers[0]));
    await processCommand(JSON.parse(json), buffers.slice(1));
  }
}

function p2Canvas(w, h) {
  const c = document.createElement("canvas");
  c.width = w;
  c.height = h;
  return c;
}

// The whole picture: every layer replayed, laid over each other in layer order.
async function polar2dReplay(data) {
  const canvases = {};
  for (const ref of Object.keys(data.layers)) canvases[ref] = p2Canvas(data.width, data.height);
  // canvases off the page (a static picture kept decoded): drawn from, never shown
  for (const ref of data.offscreen || []) canvases[ref] = p2Canvas(data.width, data.height);
  const images = {};
  for (const [ref, b64] of Object.entries(data.images)) {
    const img = new Image();
    await new Promise((ok, bad) => {
      img.onload = ok;
      img.onerror = bad;
      img.src = "data:image/png;base64," + b64;
    });
    images[ref] = img;
  }
  await p2Run(data, data.messages, canvases, images);
  const out = p2Canvas(data.width, data.height);
  const o = out.getContext("2d");
  for (const ref of Object.keys(data.layers).sort((a, b) => data.layers[a] - data.layers[b])) {
    o.drawImage(canvases[ref], 0, 0);
  }
  return out.toDataURL("image/png");
}

// Each item alone, on a transparent canvas of its box [x, y, w, h] (picture pixels).
async function polar2dReplayItems(data) {
  const out = [];
  for (const item of data.items) {
    const [x, y, w, h] = item.box;
    const c = p2Canvas(w, h);
    c.getContext("2d").translate(-x, -y);
    await p2Run(data, item.messages, { [data.layer]: c }, {});
    out.push(c.toDataURL("image/png"));
  }
  return out;
}
