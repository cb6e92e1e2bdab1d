/**
 * The notes of layers that drew a summary instead of everything (see `RENDER_BUDGET`), one line
 * each at the top left on a translucent box, so that a reader (and an export) knows what is missing.
 * @module
 */
import { textHeight, textWidth } from "../placement.js";
import type { Layer } from "./frame.js";

export const notesLayer: Layer = {
  name: "notes",
  draw(f) {
    if (f.notes.length === 0 || !f.drawsStatic) return;
    const { ctx, theme, fontSize } = f;
    const lineHeight = textHeight(fontSize);
    const pad = 4;
    const w = Math.max(...f.notes.map((n) => textWidth(n, fontSize))) + 2 * pad;
    const h = f.notes.length * lineHeight + 2 * pad;
    ctx.globalAlpha = 0.85;
    ctx.fillStyle = theme.background;
    ctx.fillRect(8, 8, Math.min(w, f.vp.cssWidth - 16), h);
    ctx.globalAlpha = 1;
    ctx.fillStyle = theme.text;
    ctx.textAlign = "left";
    ctx.textBaseline = "top";
    f.notes.forEach((note, i) => {
      ctx.fillText(note, 8 + pad, 8 + pad + i * lineHeight);
    });
  },
};
