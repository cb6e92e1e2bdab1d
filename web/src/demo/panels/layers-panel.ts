/**
 * The layers panel: one check box per layer (from the model's layer table), the sample step δ
 * and the sampling method, with the largest distance between the two methods' points.
 * @module
 */

import { t } from "../../i18n/demo-translator.js";
import { LAYERS, type LayerKey, type SampleMethod } from "../../model/model.js";
import type { DemoApp } from "../app.js";
import { SAMPLE_STEP_RANGE } from "../page/state-limits.js";
import { byId, fmt, fmtSmall, h } from "./markup.js";

export interface LayersPanel {
  /** Sets the check boxes and the sampling controls from the figure. */
  sync(): void;
  /** The brute-force / forward-difference comparison line. */
  refreshDifference(): void;
  /** The language changed: the check boxes' labels and the numbers. */
  relabel(): void;
}

export function mountLayersPanel(app: DemoApp): LayersPanel {
  const { figure } = app;
  const list = byId("layer-list");
  const deltaInput = byId<HTMLInputElement>("delta-input");
  deltaInput.min = String(SAMPLE_STEP_RANGE.min);
  deltaInput.max = String(SAMPLE_STEP_RANGE.max);
  const deltaOutput = byId<HTMLOutputElement>("delta-output");
  const differenceOutput = byId("difference-output");
  const radios = () => document.querySelectorAll<HTMLInputElement>('input[name="method"]');
  const boxes = new Map<LayerKey, HTMLInputElement>();

  const refreshDifference = () => {
    const d = figure.maxSampleDifference;
    const spp = Math.max(1, Math.round(1 / figure.sampleStep));
    differenceOutput.textContent =
      figure.segmentCount > 0 && typeof d === "number"
        ? `${t.plural("demo.difference.steps", spp)} ${t("demo.difference", { d: fmtSmall(d) })}`
        : "";
  };
  const labels = new Map<LayerKey, HTMLElement>();
  const layerLabel = (key: LayerKey, fallback: string) => t.lookup(`layer.${key}`) ?? fallback;
  for (const { key, label } of LAYERS) {
    const box = h("input", { type: "checkbox", id: `layer-${key}` });
    box.addEventListener("change", () => {
      figure.setLayers({ [key]: box.checked });
      app.save();
      app.refreshSampling();
      app.showParameter(); // texts that say whether a layer is on (the de Boor readout)
    });
    boxes.set(key, box);
    const text = h("span", { text: layerLabel(key, label) });
    labels.set(key, text);
    list.append(h("label", { class: "check", for: `layer-${key}` }, box, " ", text));
  }
  deltaInput.addEventListener("input", () => {
    figure.sampleStep = Number(deltaInput.value);
    deltaOutput.textContent = fmt(Number(deltaInput.value), 2);
    app.refreshSampling();
    app.save();
  });
  for (const radio of radios()) {
    radio.addEventListener("change", () => {
      if (!radio.checked) return;
      figure.sampleMethod = radio.value as SampleMethod;
      if (!figure.layers.samples) {
        figure.setLayers({ samples: true });
        app.syncControls();
      }
      app.refreshSampling();
      app.save();
    });
  }
  return {
    sync() {
      const layers = figure.layers;
      for (const [key, box] of boxes) box.checked = layers[key];
      deltaInput.value = String(figure.sampleStep);
      deltaOutput.textContent = fmt(figure.sampleStep, 2);
      for (const radio of radios()) radio.checked = radio.value === figure.sampleMethod;
    },
    refreshDifference,
    relabel() {
      for (const { key, label } of LAYERS) labels.get(key)?.replaceChildren(layerLabel(key, label));
      deltaOutput.textContent = fmt(figure.sampleStep, 2);
      refreshDifference();
    },
  };
}
