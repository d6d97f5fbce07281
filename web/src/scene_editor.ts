// Scene editing in the page, as in MoveIt's planning scene: the table height and each box's
// name, centre and size, boxes added and removed, applied with `PUT /api/scene` (the server
// checks it and restarts the session in it). Boxes can also be dragged in the 3D view.

import { button, element } from "./dom";
import type { Scene, Vec3 } from "./protocol";

function numberInput(value: number, label: string, step = "0.01"): HTMLInputElement {
  const input = element("input", { type: "number", step, "aria-label": label });
  input.value = String(value);
  return input;
}

export class SceneEditor {
  readonly panel: HTMLFieldSetElement;
  private readonly rows = element("div", { id: "scene-boxes" });
  private readonly table = element("input", { type: "checkbox", id: "scene-table" });
  private readonly height = numberInput(0, "table height (m)");
  private scene: Scene = { table: null, box: [] };
  /// Called with the scene to apply.
  onApply: (scene: Scene) => void = () => {};
  /// Called when dragging boxes in the view is switched on or off.
  onDragging: (on: boolean) => void = () => {};

  constructor() {
    const drag = element("input", { type: "checkbox", id: "scene-drag" });
    drag.addEventListener("change", () => this.onDragging(drag.checked));
    this.panel = element(
      "fieldset",
      { id: "scene-editor" },
      element("legend", {}, "Scene"),
      element("label", {}, this.table, " table top at z = ", this.height, " m"),
      this.rows,
      element(
        "div",
        { class: "row" },
        button("Add box", "scene-add", () => this.add()),
        button("Apply scene", "scene-apply", () => this.onApply(this.read())),
      ),
      element("label", {}, drag, " drag boxes in the view (applied on release)"),
    );
  }

  /// Shows `scene` (the server's).
  show(scene: Scene) {
    this.scene = structuredClone(scene);
    this.table.checked = scene.table !== null;
    this.height.value = String(scene.table?.height ?? 0);
    this.rows.replaceChildren(...scene.box.map((b, i) => this.row(b, i)));
  }

  private row(b: Scene["box"][number], i: number): HTMLElement {
    const name = element("input", { type: "text", "aria-label": `box ${i + 1} name`, size: "8" });
    name.value = b.name;
    const center = b.center.map((v, k) => numberInput(v, `box ${i + 1} centre ${"xyz"[k]}`));
    const size = b.size.map((v, k) => numberInput(v, `box ${i + 1} size ${"xyz"[k]}`));
    const remove = button("remove", `scene-remove-${i}`, () => {
      this.scene = this.read();
      this.scene.box.splice(i, 1);
      this.show(this.scene);
    }, { class: "small" });
    return element(
      "div",
      { class: "scene-box", "data-box": String(i) },
      name,
      element("span", {}, " centre "),
      ...center,
      element("span", {}, " size "),
      ...size,
      remove,
    );
  }

  private add() {
    const scene = this.read();
    let n = scene.box.length + 1;
    while (scene.box.some((b) => b.name === `box${n}`)) n++;
    scene.box.push({ name: `box${n}`, center: [0.45, -0.2, 0.1], size: [0.1, 0.1, 0.2] });
    this.show(scene);
  }

  /// The scene as the form now says.
  read(): Scene {
    const box = Array.from(this.rows.children).map((row) => {
      const inputs = Array.from(row.querySelectorAll("input"));
      const values = inputs.slice(1).map((i) => Number(i.value));
      return { name: inputs[0].value, center: values.slice(0, 3) as Vec3, size: values.slice(3, 6) as Vec3 };
    });
    return { table: this.table.checked ? { height: Number(this.height.value) } : null, box };
  }
}
