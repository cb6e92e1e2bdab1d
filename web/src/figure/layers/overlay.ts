/**
 * The host's overlay paths (`Figure.setOverlay`, e.g. a dashed ghost of a transformed curve),
 * drawn above the curve so that exports include them.
 * @module
 */
import type { Theme } from "../theme.js";
import type { Layer } from "./frame.js";
import { strokePolyline } from "./path.js";
import { RENDER_SIZES } from "./sizes.js";

/** Resolves an overlay colour: a colour as is; `--bspline-<key>` / `--bspline-fig-<key>` from the theme; else the accent. */
export function overlayColor(color: string | undefined, theme: Theme): string {
  const c = color?.trim();
  if (!c) return theme.accent;
  if (!c.startsWith("--")) return c;
  const m = /^--bspline-(?:fig-)?([a-z0-9]+)$/i.exec(c);
  const key = m?.[1] as keyof Theme | undefined;
  const own = key !== undefined && key !== "font" && key !== "palette" && Object.hasOwn(theme, key);
  const value = own ? theme[key] : undefined;
  return typeof value === "string" ? value : theme.accent;
}

/** The overlay: in a big figure's dynamic pass, so that a panel can change it on every step of
 * a drag without the static pass being drawn again. */
export const overlayLayer: Layer = {
  name: "overlay",
  draw(f) {
    if (!f.drawsDynamic) return;
    for (const path of f.state.overlay ?? []) {
      if (path.points.length < 4) continue;
      strokePolyline(
        f.ctx,
        f.vp,
        path.points,
        {
          color: overlayColor(path.color, f.theme),
          width: path.width ?? RENDER_SIZES.overlayWidth,
          dash: path.dash ?? [],
          alpha: 0.9,
        },
        path.closed,
      );
    }
  },
};
