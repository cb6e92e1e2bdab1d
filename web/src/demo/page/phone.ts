/**
 * The single-column layout (phones, narrow windows): the lesson panel moves from the panels to
 * right under the figure, so that the lesson's text and the figure are on the screen together;
 * in portrait the figure also stays at the top while the text scrolls under it (demo-modes.css). The
 * move is in the DOM, not only visual, so that reading and Tab order follow what is seen. Wide
 * layouts get the panel back at the top of the panels.
 * @module
 */
import { byId } from "../panels/markup.js";

/** Where the layout is one column (demo-panels.css and demo-modes.css use the same width). */
export const SINGLE_COLUMN = "(max-width: 999px)";

export function mountPhoneLayout(): void {
  const lesson = byId("lesson-heading").closest("section") as HTMLElement;
  const panels = lesson.parentElement as HTMLElement;
  const anchor = byId("message");
  const media = matchMedia(SINGLE_COLUMN);
  const place = () => {
    const focused = lesson.contains(document.activeElement) ? document.activeElement : null;
    if (media.matches) anchor.after(lesson);
    else panels.prepend(lesson);
    lesson.classList.toggle("under-figure", media.matches);
    (focused as HTMLElement | null)?.focus({ preventScroll: true });
  };
  media.addEventListener("change", place);
  place();
}
