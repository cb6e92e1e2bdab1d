/**
 * The demo when the WebAssembly core did not load (a 404, a file that is not the core, a page
 * policy without `'wasm-unsafe-eval'`): where the figure would be, an alert says the cause and
 * what to allow (core/load-failure.ts); the rest of the page that needs no curve keeps working: the
 * lessons' text (the list, Previous / Next), the glossary, the formulas, the language and the
 * theme menus. The controls of the figure are disabled, since there is no figure to edit.
 * @module
 */
import { loadFailureMessage } from "../../core/load-failure.js";
import { t } from "../../i18n/demo-translator.js";
import { renderFormulas } from "../maths/formulas.js";
import { mountCollapsibles, openLinkedPanels } from "../panels/collapsible.js";
import { mountGlossary } from "../panels/glossary.js";
import { localized } from "../panels/lesson-panel.js";
import { byId, h } from "../panels/markup.js";
import { LESSONS } from "./course.js";
import { mountLanguageSelect } from "./locale.js";
import type { Start } from "./persistence.js";

/** Shows the failure and a text-only page; `start` names the lesson to show first. */
export function showLoadFailure(error: unknown, start: Start): void {
  byId("figure-fallback").remove();
  const alert = h("p", { id: "load-failure", class: "load-failure", role: "alert" });
  byId("figure-host").append(alert);
  for (const fieldset of document.querySelectorAll<HTMLFieldSetElement>(".stage fieldset")) {
    fieldset.disabled = true;
  }
  const link = start.lessonLink;
  let lesson = link && "index" in link ? link.index : (start.state.lesson ?? 0);
  const render = () => {
    alert.textContent = loadFailureMessage(error, t);
    renderLesson(lesson, (i) => {
      lesson = i;
      render();
    });
    mountGlossary(byId("glossary-body"));
    renderFormulas(document);
  };
  mountCollapsibles(document);
  mountLanguageSelect(byId<HTMLSelectElement>("language-select"), render, (message) => {
    byId("message").textContent = message;
  });
  render();
  document.documentElement.dataset.ready = "failed";
}

/** The lesson's text, the list and Previous / Next (no figure: the lesson's figure is not shown). */
function renderLesson(i: number, go: (i: number) => void): void {
  const index = Math.max(0, Math.min(LESSONS.length - 1, i));
  const lesson = LESSONS[index];
  const text = localized(lesson);
  const select = byId<HTMLSelectElement>("lesson-select");
  select.replaceChildren(
    ...LESSONS.map((l, j) =>
      h("option", { value: String(j), text: `${j + 1}. ${localized(l).title}` }),
    ),
  );
  select.value = String(index);
  select.onchange = () => go(Number(select.value));
  byId("lesson-counter").textContent = t("demo.lesson.counter", {
    n: index + 1,
    count: LESSONS.length,
  });
  const title = byId("lesson-title");
  title.textContent = text.title;
  if (text.lang) title.lang = text.lang;
  else title.removeAttribute("lang");
  byId("lesson-section").replaceChildren(
    t("demo.lesson.notes"),
    " ",
    h("span", { lang: "en", text: lesson.notesSection }),
  );
  const body = byId("lesson-body");
  body.innerHTML = text.html; // static, trusted markup written for the demo (course.ts)
  if (text.htmlLang) body.lang = text.htmlLang;
  else body.removeAttribute("lang");
  renderFormulas(body);
  openLinkedPanels(body);
  const prev = byId<HTMLButtonElement>("lesson-prev");
  const next = byId<HTMLButtonElement>("lesson-next");
  prev.disabled = index === 0;
  next.disabled = index === LESSONS.length - 1;
  prev.onclick = () => go(index - 1);
  next.onclick = () => go(index + 1);
  byId<HTMLButtonElement>("lesson-reload").disabled = true;
}
