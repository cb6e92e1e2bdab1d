// Collects what a lecturer's page would observe, for tests/package/package.test.ts.
const violations = [];
document.addEventListener("securitypolicyviolation", (e) => violations.push(e.violatedDirective));
await customElements.whenDefined("bspline-demo");
const good = document.getElementById("good");
const bad = document.getElementById("bad");
await good.ready;
const handles = [...good.shadowRoot.querySelectorAll("[part~=handle]")].map((h) =>
  h.getAttribute("aria-label"),
);
document.getElementById("result").textContent = JSON.stringify({
  segmentCount: good.segmentCount,
  points: good.points,
  closed: good.closed,
  handles,
  canvas: good.shadowRoot.querySelectorAll("canvas[part~=canvas]").length,
  badText: bad.shadowRoot.textContent.includes("points"),
  violations,
});
