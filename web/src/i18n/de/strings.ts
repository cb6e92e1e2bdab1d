/**
 * The German strings of the figure and the element (complete: every key of `en.ts`, the same
 * `{parameters}`); the demo's own are in `de/demo.ts`. Terms as in German computer-graphics
 * lectures: Kontrollpunkt, Kontrollpolygon, Segment, Knoten, konvexe Hülle, Blending-Funktion,
 * Vorwärtsdifferenzen, Krümmungskamm.
 * @module
 */
import type { StringKey } from "../en/strings.js";

export const de: Readonly<Record<StringKey, string>> = {
  // ─── the language itself ──────────────────────────────────────────────────
  // "(1,5; 2)": the decimal comma needs another separator between the two numbers.
  "number.pairSeparator": "; ",

  // ─── counts ───────────────────────────────────────────────────────────────
  "count.points.one": "{count} Kontrollpunkt",
  "count.points.other": "{count} Kontrollpunkte",
  "count.segments.one": "{count} Segment",
  "count.segments.other": "{count} Segmente",

  // ─── the figure (shared by the demo and the element) ──────────────────────
  "figure.label": "B-Spline-Abbildung",
  "figure.help":
    "Die Pfeiltasten verschieben den Punkt um 1 (mit Umschalt um 10). Entf löscht ihn. Eingabe wählt ihn aus. Strg+Z macht rückgängig.",
  "figure.helpRoving":
    "Die Pfeiltasten verschieben den Punkt um 1 (mit Umschalt um 10). Entf löscht ihn. Eingabe wählt ihn aus. Strg+Z macht rückgängig. Bild auf und Bild ab gehen zum vorigen und zum nächsten Punkt.",
  "figure.canvasReduced":
    "Diese Abbildung ist größer, als ein Browser in voller Auflösung zeichnen kann: Sie wird mit {percent} % davon gezeichnet. Eine kleinere Breite oder Höhe zeichnet sie scharf.",
  "figure.limit.points":
    "Eine Abbildung hier fasst höchstens {max} Kontrollpunkte: Es wurde nichts hinzugefügt. Löschen Sie zuerst Punkte, oder beginnen Sie eine neue Abbildung.",
  "figure.limit.coordinate":
    "Punkte bleiben hier innerhalb von ±{max}: Diese Änderung brächte einen darüber hinaus, deshalb wurde sie nicht ausgeführt.",
  "figure.handle": "Kontrollpunkt P{index} bei {position}",
  "figure.hint.open.one": "Noch {count} Punkt hinzufügen, dann erscheint das erste Segment Q₃",
  "figure.hint.open.other": "Noch {count} Punkte hinzufügen, dann erscheint das erste Segment Q₃",
  "figure.hint.closed.one": "Noch {count} Punkt hinzufügen, dann erscheint die geschlossene Kurve",
  "figure.hint.closed.other":
    "Noch {count} Punkte hinzufügen, dann erscheint die geschlossene Kurve",
  "figure.description.open": "Offener uniformer kubischer B-Spline: {points}, {segments}{range}",
  "figure.description.closed":
    "Geschlossener uniformer kubischer B-Spline: {points}, {segments}{range}",
  "figure.selected.point": "{point} ausgewählt.",
  "figure.selected.pointShapes": "{point} ausgewählt: er formt {segments}.",
  "figure.selected.segment":
    "{segment} ausgewählt: bestimmt durch {points}, innerhalb ihrer konvexen Hülle.",
  "figure.movePrompt": "Klicken Sie an die Stelle, an die {point} soll. Escape bricht ab.",
  "figure.readOnly": "Diese Abbildung ist schreibgeschützt.",
  "figure.deleteMissing": "Es gibt keinen Kontrollpunkt P{index}, der gelöscht werden könnte.",
  "figure.clamp.closed": "Enden klemmen geht nur bei offenen Kurven.",
  "figure.clamp.few": "Zum Klemmen der Enden braucht es mindestens 2 Punkte.",
  "figure.clamp.done": "Die Enden sind bereits geklemmt.",

  // ─── <bspline-demo> ───────────────────────────────────────────────────────
  "element.play": "Abspielen",
  "element.pause": "Anhalten",
  "element.parameter": "Globaler Parameter u",
  "element.parameterValue": "u = {u}, Segment {segment}, lokales t = {t}",
  "element.readout": "u = {u} · {segment}, t = {t}",
  "element.blendingWeights": "Blending-Funktionen bei t = {t}: {weights}",

  // ─── a failed load of the WebAssembly core (the demo and every element) ──
  "load.csp":
    "Der B-Spline-Kern (WebAssembly) wurde von der Content-Security-Policy dieser Seite blockiert. Um ihn zu erlauben, ergänzen Sie 'wasm-unsafe-eval' in script-src: script-src 'self' 'wasm-unsafe-eval'.",
  "load.http":
    "Der B-Spline-Kern konnte nicht geladen werden: {url} antwortete mit HTTP {status}. Legen Sie die .wasm-Datei unter diese Adresse (oder erlauben Sie dem Server, sie auszuliefern).",
  "load.network":
    "Der B-Spline-Kern konnte nicht von {url} abgerufen werden ({detail}). Prüfen Sie die Adresse; unter einer Content-Security-Policy muss connect-src sie erlauben.",
  "load.compile":
    "Die Datei unter {url} ist nicht der B-Spline-Kern (WebAssembly): Sie ließ sich nicht kompilieren ({detail}).",
  "load.compile.inline": "Der B-Spline-Kern (WebAssembly) ließ sich nicht kompilieren ({detail}).",
  "load.unknown": "Der B-Spline-Kern (WebAssembly) konnte nicht geladen werden ({detail}).",

  // ─── the element's attribute messages ─────────────────────────────────────
  "attr.points.json": "points: erwartet wird ein JSON-Array von [x, y]-Paaren ({detail})",
  "attr.points.notArray": "erwartet wird ein Array von [x, y]-Paaren, nicht {value}",
  "attr.points.length.one": "P{index} hat {count} Wert, erwartet wird ein [x, y]-Paar",
  "attr.points.length.other": "P{index} hat {count} Werte, erwartet wird ein [x, y]-Paar",
  "attr.points.tooMany": "{count} Punkte, mehr als die {max}, die eine Abbildung fasst",
  "attr.points.notPair": "P{index} ist {value}, erwartet wird ein [x, y]-Paar",
  "attr.coordinate.notNumber": "{where} ist {value}, erwartet wird eine Zahl",
  "attr.coordinate.notFinite": "{where} ist {value}, erwartet wird eine endliche Zahl",
  "attr.value.array": "ein Array",
  "attr.value.object": "ein Objekt",
  "attr.value.text": "der Text {text}",
  "attr.value.type": "vom Typ {type}",
  "attr.tooFew.open.one":
    "points: {count} Punkt ergibt kein Segment; eine offene Kurve braucht mindestens {need}",
  "attr.tooFew.open.other":
    "points: {count} Punkte ergeben kein Segment; eine offene Kurve braucht mindestens {need}",
  "attr.tooFew.closed.one":
    "points: {count} Punkt ergibt kein Segment; eine geschlossene Kurve braucht mindestens {need}",
  "attr.tooFew.closed.other":
    "points: {count} Punkte ergeben kein Segment; eine geschlossene Kurve braucht mindestens {need}",
  "attr.number.nan": "{name}: erwartet wird eine Zahl ({unit}), nicht {text}",
  "attr.number.range": "{name}: {value} liegt außerhalb von {min}…{max} {unit}",
  "attr.unit.pixels": "Pixel",
  "attr.unit.speed": "Segmente pro Sekunde",
  "attr.layers.mixed":
    "layers: entweder eine Liste von Namen oder nur Änderungen +name/-name, nicht beides ({text})",
  "attr.layers.unknown.one": "layers: unbekannter Name {names} (bekannt: {known})",
  "attr.layers.unknown.other": "layers: unbekannte Namen {names} (bekannt: {known})",
  "attr.lesson.unknown": "lesson: unbekannte Lektion {name} (bekannt: {known})",

  // ─── the lesson presets' captions ─────────────────────────────────────────
  "preset.local-control.caption":
    "Lokale Kontrolle: P₄ formt nur Q₄…Q₇, die vier Segmente, zu denen er gehört. Wählen Sie ihn aus oder ziehen Sie ihn: Q₃ und Q₈ bewegen sich nicht.",
  "preset.segments.caption":
    "Sieben Punkte, vier Segmente Q₃…Q₆: Q₃ ist ausgewählt und allein durch P₀…P₃ bestimmt; die Knoten sind die Stellen, an denen die Segmente aneinanderstoßen.",
  "preset.continuity.caption":
    "Im Knoten t₄, wo Q₃ endet und Q₄ beginnt, haben beide Segmente dasselbe Q′ und Q″: die Bedingungen, die die Basismatrix festlegen.",
  "preset.convex-hull.caption":
    "Jedes Segment liegt in der konvexen Hülle seiner vier Kontrollpunkte.",
  "preset.closed-m6.caption":
    "Geschlossene Kurve, m = 6: P₄ = P₀, P₅ = P₁, P₆ = P₂, daher schließen sich die Segmente Q₃…Q₆ zu einer Schleife. Ziehen Sie P₄ von P₀ weg, um sie zu öffnen.",
  "preset.triplicate.caption":
    "P₃ = P₄ = P₅: Ein dreifach wiederholter Kontrollpunkt wird interpoliert.",
  "preset.bezier-vs-bspline.caption":
    "Dieselben sieben Punkte als uniformer kubischer B-Spline (vier Segmente, lokal) und als eine Bézier-Kurve vom Grad 6 (gestrichelt, global).",
  "preset.forward-differences.caption":
    "Abtastpunkte bei δ = 0,05, berechnet mit Vorwärtsdifferenzen: drei Additionen pro Punkt.",
  "preset.smoothness.caption":
    "Stetigkeit zweiter Ordnung: Der Krümmungskamm ändert sich über jeden Knoten hinweg glatt, auch wenn Sie einen Punkt ziehen.",
  "preset.blending.caption":
    "Q(t) = Σ B(t)·P: Die vier Blending-Funktionen gewichten die vier Kontrollpunkte eines Segments.",

  // ── #9 advanced mode: the figure's words for general curves ──────────────────
  "advanced.figure.dataHandle": "Datenpunkt D{index} bei ({x}; {y})",
  "advanced.figure.describe":
    "Offener B-Spline vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeClosed":
    "Geschlossener B-Spline vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeRational":
    "Offener rationaler B-Spline (NURBS) vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeRationalClosed":
    "Geschlossener rationaler B-Spline (NURBS) vom Grad {degree}: {points} Kontrollpunkte, {spans} Intervalle",
  "advanced.figure.describeInterpolation":
    "Uniformer kubischer B-Spline durch {points} Datenpunkte: {spans} Segmente",
  "advanced.figure.describeInterpolationClosed":
    "Geschlossener uniformer kubischer B-Spline durch {points} Datenpunkte: {spans} Segmente",
  "advanced.figure.dataSelected":
    "{point} ausgewählt: Die Kurve geht durch ihn; wer ihn verschiebt, verschiebt jeden Kontrollpunkt.",
  "advanced.figure.pointShapes": "{point} ausgewählt: Er formt {spans}.",
  "advanced.figure.pointSelected": "{point} ausgewählt.",
  "advanced.figure.spanSelected":
    "{span} ausgewählt: bestimmt durch {points}, innerhalb ihrer konvexen Hülle.",
};
