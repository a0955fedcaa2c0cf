// The editable list of local controls: one card per control (kind, where,
// size, radius, zone shape, layers, law, transition scheme and rows,
// direction), delete, "move" (the next click on the part places it again),
// and undo over every change. Each card has an error line for the messages
// that name it.
import { controlCss } from "./overlays.js";

const OPTIONS = {
  kind: ["vertex", "edge", "face"],
  shape: ["default", "circle", "square"],
  layers: ["constant", "ramp", "sinusoidal", "parabolic", "fibonacci"],
  law: ["parabolic", "linear", "geometric"],
  scheme: ["staged", "immediate"],
};

const fmt = (x) => String(Math.round(x * 1e6) / 1e6);
const parseVec = (text) => {
  const v = text.split(/[ ,;]+/).filter(Boolean).map(Number);
  return v.length === 3 && v.every(Number.isFinite) ? v : null;
};

export class ControlList {
  // onChange(controls, reason) after every change; onSelect(i) on focus.
  constructor(root, undoButton, { onChange, onSelect }) {
    this.root = root;
    this.undoButton = undoButton;
    this.onChange = onChange;
    this.onSelect = onSelect;
    this.controls = [];
    this.history = [];
    this.moving = -1;
    undoButton.addEventListener("click", () => this.undo());
  }

  snapshot() {
    this.history.push(JSON.stringify(this.controls));
    if (this.history.length > 200) this.history.shift();
    this.undoButton.disabled = false;
  }

  undo() {
    const last = this.history.pop();
    if (last === undefined) return;
    this.controls = JSON.parse(last);
    this.undoButton.disabled = this.history.length === 0;
    this.render();
    this.onChange(this.controls, "undo");
  }

  // A click on the part: a new control there, or the moved one.
  place(snapped, normal, defaults) {
    this.snapshot();
    if (this.moving >= 0 && this.moving < this.controls.length) {
      Object.assign(this.controls[this.moving], { kind: snapped.kind, location: snapped.location, normal });
      this.moving = -1;
    } else {
      this.controls.push({
        kind: snapped.kind, location: snapped.location, normal, size: defaults.size, radius: defaults.radius,
        shape: "default", layers: "constant", layerCount: 0, law: "parabolic", scheme: "staged", transitionLayers: 0,
        direction: [0, 0, 0],
      });
    }
    this.render();
    this.onChange(this.controls, "place");
  }

  update(i, patch) {
    this.snapshot();
    Object.assign(this.controls[i], patch);
    this.render();
    this.onChange(this.controls, "edit");
  }

  remove(i) {
    this.snapshot();
    this.controls.splice(i, 1);
    this.render();
    this.onChange(this.controls, "delete");
  }

  clearAll() {
    this.controls = [];
    this.history = [];
    this.undoButton.disabled = true;
    this.render();
  }

  // Messages that name a control (index → text); others are cleared.
  showErrors(byControl) {
    this.root.querySelectorAll(".control").forEach((card, i) => {
      const text = byControl.get(i) ?? "";
      card.querySelector(".control-error").textContent = text;
      card.classList.toggle("has-error", text !== "");
    });
  }

  render() {
    this.root.replaceChildren(...this.controls.map((c, i) => this.card(c, i)));
  }

  card(c, i) {
    const card = document.createElement("div");
    card.className = "control";
    card.dataset.index = String(i);
    card.style.setProperty("--c", controlCss(i));
    const select = (field) =>
      `<select data-field="${field}">${OPTIONS[field].map((o) => `<option${o === c[field] ? " selected" : ""}>${o}</option>`).join("")}</select>`;
    card.innerHTML = `
      <div class="head"><b>#${i} ${select("kind")}</b>
        <span><button data-act="move" title="click the part to place it again">${this.moving === i ? "click part…" : "Move"}</button>
        <button data-act="delete">Delete</button></span></div>
      <div class="where">@ <input data-field="location" size="26" value="${c.location.map(fmt).join(", ")}"></div>
      <div class="grid">
        <label>size</label><input data-field="size" type="number" step="any" value="${c.size}">
        <label>radius</label><input data-field="radius" type="number" step="any" value="${c.radius}">
        <label>zone</label>${select("shape")}
        <label>layers</label><span>${select("layers")} <input data-field="layerCount" type="number" min="0" step="1" value="${c.layerCount}" style="width:48px" title="layer count (0: as many as fit)"></span>
        <label>law</label>${select("law")}
        <label>transition</label><span>${select("scheme")} <input data-field="transitionLayers" type="number" min="0" max="10" step="1" value="${c.transitionLayers ?? 0}" style="width:48px" title="transition rows of the chamber beyond R (0-10; not at vertices and edges in quad faces)"></span>
        <label>direction</label><input data-field="direction" value="${c.direction.map(fmt).join(", ")}" title="quad direction dx, dy, dz (0, 0, 0: the face's own)">
      </div>
      <div class="control-error"></div>`;
    card.addEventListener("focusin", () => this.onSelect(i));
    card.addEventListener("change", (ev) => {
      const field = ev.target.dataset.field;
      if (!field) return;
      const raw = ev.target.value;
      let value = raw;
      if (field === "size" || field === "radius") value = Number(raw);
      else if (field === "layerCount" || field === "transitionLayers") value = Math.max(0, Math.round(Number(raw)));
      else if (field === "location" || field === "direction") {
        value = parseVec(raw);
        if (!value) {
          card.querySelector(".control-error").textContent = `${field}: three numbers x, y, z`;
          return;
        }
      }
      this.update(i, { [field]: value });
    });
    card.addEventListener("click", (ev) => {
      const act = ev.target.dataset.act;
      if (act === "delete") this.remove(i);
      if (act === "move") {
        this.moving = this.moving === i ? -1 : i;
        this.render();
      }
    });
    return card;
  }
}
