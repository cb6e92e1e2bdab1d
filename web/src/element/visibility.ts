/**
 * One IntersectionObserver for every `<bspline-demo>` on the page: the core is loaded when the
 * first figure comes within 200px of the viewport; afterwards it pauses animations off screen.
 * Without IntersectionObserver every figure counts as visible.
 * @module
 */

let observer: IntersectionObserver | undefined;
const onVisibility = new WeakMap<Element, (visible: boolean) => void>();

/** Calls `callback` whenever `el` comes near the viewport or leaves it. */
export function observeVisibility(el: Element, callback: (visible: boolean) => void): void {
  if (typeof IntersectionObserver === "undefined") {
    callback(true);
    return;
  }
  observer ??= new IntersectionObserver(
    (entries) => {
      for (const entry of entries) onVisibility.get(entry.target)?.(entry.isIntersecting);
    },
    { rootMargin: "200px" },
  );
  onVisibility.set(el, callback);
  observer.observe(el);
}

export function unobserveVisibility(el: Element): void {
  observer?.unobserve(el);
  onVisibility.delete(el);
}
