/**
 * The sticky stage: on wide screens the stage stays in view while the panels scroll. When it is
 * taller than the window it sticks further up, by its bottom edge, but never so far that the
 * figure's top leaves the window: the figure (where the affine preview shows) stays whole, the
 * toolbar comes back at the top of the page and the end of the weights list at its end. A
 * focused control of the stage (the toolbar, say) is kept in the window too: the keyboard focus
 * never hides above it.
 * @module
 */

export function mountStickyStage(stage: HTMLElement, figureHost: HTMLElement): void {
  const stageFocus = (): Element | null => {
    const a = document.activeElement;
    return a && a !== document.body && stage.contains(a) ? a : null;
  };
  const place = (focused: Element | null = stageFocus()) => {
    const stageTop = stage.getBoundingClientRect().top;
    const figureTop = figureHost.getBoundingClientRect().top - stageTop;
    const byBottom = Math.min(8, window.innerHeight - stage.offsetHeight - 8);
    let top = Math.max(byBottom, 8 - figureTop);
    if (focused) top = Math.max(top, 8 - (focused.getBoundingClientRect().top - stageTop));
    stage.style.top = `${Math.min(8, top)}px`;
  };
  new ResizeObserver(() => place()).observe(stage);
  window.addEventListener("resize", () => place());
  stage.addEventListener("focusin", (e) => place(e.target as Element));
  stage.addEventListener("focusout", (e) => {
    const next = e.relatedTarget as Element | null;
    if (!next || !stage.contains(next)) place(null);
  });
}
