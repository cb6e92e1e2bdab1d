// The script of figure-events.html: read a figure's points after each edit by the reader (the
// `change` event), and set its `closed` property from a checkbox.
const figure = document.getElementById("figure");
const closed = document.getElementById("closed");
const readout = document.getElementById("readout");

function show(points, isClosed) {
  const lines = points.map(([x, y], i) => `P${i} = (${x}, ${y})`);
  readout.textContent = `${figure.segmentCount} segments, ${isClosed ? "closed" : "open"}\n${lines.join("\n")}`;
}

await customElements.whenDefined("bspline-demo");
await figure.ready; // resolves once the figure is drawn
closed.checked = figure.closed;
show(figure.points, figure.closed);

// After each edit by the reader (not after the assignments of this script).
figure.addEventListener("change", (event) => {
  closed.checked = event.detail.closed;
  show(event.detail.points, event.detail.closed);
});

closed.addEventListener("change", () => {
  figure.closed = closed.checked;
  show(figure.points, figure.closed);
});
