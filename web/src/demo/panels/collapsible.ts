/**
 * Panels that fold away: a `<section data-collapsible>` keeps its `<h2>` and shows the rest only
 * when opened, through a button inside the heading (the disclosure pattern: `aria-expanded`,
 * `aria-controls`), so that the page stays short. A lesson opens the panels its text links to,
 * and following a link to a folded panel opens it.
 * @module
 */

/** Makes every `section[data-collapsible]` under `root` foldable, folded. */
export function mountCollapsibles(root: ParentNode = document): void {
  for (const section of root.querySelectorAll<HTMLElement>("section[data-collapsible]")) {
    const heading = section.querySelector("h2");
    if (!heading || heading.querySelector("button")) continue;
    const body = document.createElement("div");
    body.className = "panel-body";
    body.id = `${section.id || heading.id}-body-fold`;
    body.append(...[...section.childNodes].filter((n) => n !== heading));
    section.append(body);
    const button = document.createElement("button");
    button.type = "button";
    button.className = "fold";
    button.setAttribute("aria-controls", body.id);
    button.append(...heading.childNodes);
    heading.append(button);
    button.addEventListener("click", () => setOpen(section, !isOpen(section)));
    setOpen(section, false);
  }
  // A link to a folded panel opens it (the browser then scrolls to it).
  (root as Document).addEventListener?.("click", (e) => {
    const a = (e.target as Element | null)?.closest?.("a[href^='#']");
    const target = a ? document.getElementById(a.getAttribute("href")?.slice(1) ?? "") : null;
    if (target?.matches("section[data-collapsible]")) setOpen(target, true);
  });
}

export function isOpen(section: HTMLElement): boolean {
  return section.dataset.open === "true";
}

/** Opens or folds a collapsible panel. */
export function setOpen(section: HTMLElement, open: boolean): void {
  const button = section.querySelector<HTMLButtonElement>("h2 > button.fold");
  const body = section.querySelector<HTMLElement>(":scope > .panel-body");
  if (!button || !body) return;
  section.dataset.open = String(open);
  button.setAttribute("aria-expanded", String(open));
  body.hidden = !open;
}

/** Opens the collapsible panels that the links under `root` point to. */
export function openLinkedPanels(root: ParentNode): void {
  for (const a of root.querySelectorAll<HTMLAnchorElement>("a[href^='#']")) {
    const target = document.getElementById(a.getAttribute("href")?.slice(1) ?? "");
    if (target?.matches("section[data-collapsible]")) setOpen(target, true);
  }
}

/** Sets the text of a panel's heading (inside its fold button, if it has one). */
export function setHeading(headingId: string, text: string): void {
  const heading = document.getElementById(headingId);
  if (!heading) return;
  const target = heading.querySelector("button.fold") ?? heading;
  target.textContent = text;
}
