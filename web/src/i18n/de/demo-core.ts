/**
 * The German strings of one part of the demo's own panels (the page and its header, the stage, the
 * lessons, the selection and matrix, blending, layers and sampling, affine invariance, export and
 * import, the glossary, the link's and the saved session's messages, the view): every key of
 * `en/demo-core.ts`, with the same `{parameters}`. One of the parts `de/demo.ts` joins.
 * @module
 */
import type { DemoCoreKey } from "../en/demo-core.js";

export const demoDeCore: Readonly<Record<DemoCoreKey, string>> = {
  // ─── the language itself ──────────────────────────────────────────────────
  "number.listSeparator": "; ",
  "demo.language.failed":
    "Die deutschen Texte wurden nicht geladen ({detail}), die Seite bleibt deshalb englisch. Laden Sie die Seite neu, um es noch einmal zu versuchen.",

  // ─── layers ───────────────────────────────────────────────────────────────
  "layer.polygon": "Kontrollpolygon",
  "layer.curve": "Kurve",
  "layer.segmentColors": "Segmentfarben",
  "layer.labels": "Beschriftungen (Pᵢ, Qᵢ, Knoten)",
  "layer.knots": "Knoten",
  "layer.hulls": "Konvexe Hüllen",
  "layer.samples": "Abtastpunkte mit Schrittweite δ",
  "layer.polyline": "Abtastpunkte, durch Linien verbunden (MoveTo/LineTo)",
  "layer.derivatives": "Tangente Q′ und zweite Ableitung Q″",
  "layer.comb": "Krümmungskamm",
  "layer.bezierPoints": "Bézier-Kontrollpunkte jedes Segments",
  "layer.bezierCurve": "Bézier-Kurve desselben Polygons",
  "layer.weights": "Q(u) als gewichtete Summe (in der Abbildung)",
  "layer.deBoor": "de-Boor-Konstruktion",

  // ─── the demo: page and header ────────────────────────────────────────────
  "demo.title": "bspline-lab – uniforme kubische B-Splines, interaktiv",
  "demo.description":
    "Interaktive Lektionen zu uniformen kubischen B-Spline-Kurven: lokale Kontrolle, die Basismatrix, Blending-Funktionen, Vorwärtsdifferenzen, geschlossene Kurven und Interpolation.",
  "demo.skip": "Zur Kurve springen",
  "demo.tagline": "Uniforme kubische B-Spline-Kurven, interaktiv",
  "demo.language": "Sprache",
  "demo.theme": "Farbschema",
  "demo.theme.auto": "Automatisch (System)",
  "demo.theme.light": "Hell",
  "demo.theme.dark": "Dunkel",
  "demo.share": "Link zum Teilen kopieren",
  "demo.share.copied":
    "Der Link zum Teilen ist in der Zwischenablage: Er enthält die Punkte und die Einstellungen.",
  "demo.share.manual": "Kopieren Sie den Link zum Teilen aus dem Bereich „Export & Import“.",
  "demo.shareLink": "Link zum Teilen",
  "demo.api": "API-Referenz",
  "demo.docs": "Dokumentation",
  "demo.attributes": "Die Attribute des Elements <bspline-demo>, mit Live-Beispielen",
  "demo.footer":
    "Folgt dem Vorlesungsskript „Uniform cubic B-splines“ (nach Foley & van Dam). Die Kurvenmathematik läuft in Rust, kompiliert zu WebAssembly.",
  "demo.failed": "Die Demo konnte nicht starten: {detail}",
  "demo.loading": "Der WebAssembly-Kern wird geladen …",
  "demo.link.replaced.one":
    "Der Link hat seine eigene Figur an Stelle Ihrer geöffnet: Rückgängig bringt Ihre Figur zurück ({count} Punkt).",
  "demo.link.replaced.other":
    "Der Link hat seine eigene Figur an Stelle Ihrer geöffnet: Rückgängig bringt Ihre Figur zurück ({count} Punkte).",
  "demo.link.badLesson":
    "Dieser Link verlangt die Lektion „{value}“, die es nicht gibt: Die Lektionen sind von 1 bis {count} nummeriert oder benannt wie in Links der Art #lesson=closed-curves. Ihre Abbildung ist unverändert.",

  // ─── the demo: the stage (toolbar, figure, player) ───────────────────────
  "demo.stage": "Kurveneditor",
  "demo.figureLabel": "B-Spline-Kurveneditor",
  "demo.toolbar": "Bearbeiten",
  "demo.undo": "Rückgängig",
  "demo.redo": "Wiederholen",
  "demo.delete": "Punkt löschen",
  "demo.move": "Punkt versetzen …",
  "demo.triplicate": "Punkt verdreifachen",
  "demo.clamp": "Enden klemmen",
  "demo.closed": "Geschlossene Kurve",
  "demo.help":
    "Klicken oder tippen Sie auf eine freie Stelle, um einen Punkt anzuhängen, auf das Polygon, um einen einzufügen; ziehen Sie Punkte, um sie zu verschieben. Mit der Tastatur: mit Tab zu einem Punkt, die Pfeiltasten verschieben ihn (Umschalt: 10×), Entf löscht ihn.",
  "demo.counts.closed": "geschlossen",
  "demo.segment": "Segment",
  "demo.segment.none": "keines",
  "demo.player": "Animation des globalen Parameters u",
  "demo.play": "Abspielen",
  "demo.pause": "Anhalten",
  "demo.stepBack": "◀ Zurück",
  "demo.stepBack.label": "u um Δu zurück",
  "demo.stepForward": "Vor ▶",
  "demo.stepForward.label": "u um Δu vor",
  "demo.speed": "Tempo",
  "demo.stepSize": "Schrittweite Δu",
  "demo.stepSize.segment": "1 (ein Segment)",
  "demo.parameter": "Globaler Parameter u",
  "demo.readout": "u = {u} · Segment {segment} · lokales t = {t} · Q(u) = {q}",
  "demo.readout.value": "u = {u}, Segment {segment}, lokales t = {t}",
  "demo.readout.none": "Noch keine Kurve: Fügen Sie Kontrollpunkte hinzu.",
  "demo.weights": "Q(u) als gewichtete Summe",

  // ─── the demo: lessons ────────────────────────────────────────────────────
  "demo.lesson": "Lektion",
  "demo.lesson.goto": "Zur Lektion",
  "demo.lesson.prev": "← Vorige",
  "demo.lesson.next": "Nächste →",
  "demo.lesson.reset": "Abbildung dieser Lektion zurücksetzen",
  "demo.lesson.counter": "Lektion {n} von {count}",
  "demo.lesson.count.one": "{count} Lektion",
  "demo.lesson.count.other": "{count} Lektionen",
  "demo.lesson.notes": "Skript:",
  "demo.lesson.own": "Ihre Abbildung",
  "demo.lesson.ownOption": "Ihre Abbildung (keine Lektion)",
  "demo.lesson.own.where":
    "Diese Abbildung gehört zu keiner Lektion: Sie stammt aus einem geteilten Link, einer gespeicherten Sitzung oder einem Import.",
  "demo.lesson.own.how":
    "Wählen Sie eine Lektion in der Liste oder drücken Sie „Nächste“, um mit Lektion 1 zu beginnen. Eine Lektion ersetzt diese Punkte; „Rückgängig“ holt sie zurück.",

  // ─── the demo: selection and matrix equation ─────────────────────────────
  "demo.selection": "Auswahl & Matrixgleichung",
  "demo.matrix.noCurve":
    "Fügen Sie Kontrollpunkte hinzu, um eine Kurve zu erhalten (4 für eine offene, 3 für eine geschlossene Kurve).",
  "demo.matrix.none":
    "Wählen Sie ein Segment aus (anklicken oder oben wählen), um seine Matrixgleichung mit den konkreten Zahlen zu sehen; wählen Sie einen Kontrollpunkt aus, um zu sehen, welche Segmente er beeinflusst.",
  "demo.matrix.pointNone": "Dieser Punkt beeinflusst noch kein Segment.",
  "demo.matrix.point.one":
    "Lokale Kontrolle: Er beeinflusst nur {count} Segment: {segments} (hervorgehoben). Ein Punkt beeinflusst höchstens 4 Segmente.",
  "demo.matrix.point.other":
    "Lokale Kontrolle: Er beeinflusst nur {count} Segmente: {segments} (hervorgehoben). Ein Punkt beeinflusst höchstens 4 Segmente.",
  "demo.matrix.segment": "Segment {segment}",
  "demo.matrix.segment.open":
    " (i = {i}) ist durch Pᵢ₋₃…Pᵢ = {points} bestimmt; es bleibt innerhalb ihrer konvexen Hülle (schattiert).",
  "demo.matrix.segment.closed":
    " (i = {i}) ist durch Pᵢ₋₃…Pᵢ = {points} bestimmt (Indizes mod n); es bleibt innerhalb ihrer konvexen Hülle (schattiert).",
  "demo.matrix.caption": "Die Matrixgleichung des Skripts, für x und für y:",
  "demo.matrix.general": "Die Matrixgleichung",
  "demo.matrix.equation": "Gleichung für {axis}",
  "demo.matrix.typoCell": "Im Skript steht hier −1; richtig ist +1 (ein Druckfehler)",
  "demo.matrix.typo":
    "Die hervorgehobene 1 in der letzten Zeile: Im Skript steht dort −1, ein Druckfehler. d = (Pᵢ₋₃ + 4Pᵢ₋₂ + Pᵢ₋₁)/6.",
  "demo.join.summary":
    "Im Knoten {knot} (u = {u}, wo {left} auf {right} trifft): Q′ links = {d1l}, rechts = {d1r}; Q″ links = {d2l}, rechts = {d2r}; Q‴ springt um {jump} (links {d3l}, rechts {d3r}).",
  "demo.join.detail":
    "Q = {q} auf beiden Seiten. Größter Unterschied zwischen links und rechts in Q, Q′, Q″: {difference} (nur Rundung): C²-Stetigkeit. Der Sprung von Q‴ ist {formula}.",
  "demo.join.detail.closed":
    "Q = {q} auf beiden Seiten. Größter Unterschied zwischen links und rechts in Q, Q′, Q″: {difference} (nur Rundung): C²-Stetigkeit. Der Sprung von Q‴ ist {formula} (Indizes mod n).",

  // ─── the demo: blending functions ────────────────────────────────────────
  "demo.blending": "Blending-Funktionen",
  "demo.blending.local":
    "B<sub>i−3</sub>(t) … B<sub>i</sub>(t) über einem Segment, t ∈ [0, 1]; Punkte: die Gewichte beim aktuellen t.",
  "demo.blending.global":
    "Die Basisfunktion jedes Kontrollpunkts über der ganzen Kurve: ein Hügel über vier Segmente. Die vier, die den aktuellen Punkt bilden, sind farbig.",
  "demo.blending.typo":
    'Im Skript steht <span data-formula="blending-printed">B<sub>i−1</sub> = (−3t³ + 3t² − 3t + 1)/6</span>; richtig ist <span data-formula="blending-correct">(−3t³ + 3t² + 3t + 1)/6</span> (mit −3t ergäben die vier zusammen nicht 1).',

  // ─── the demo: layers and sampling ───────────────────────────────────────
  "demo.layers": "Ebenen",
  "demo.layers.legend": "In der Abbildung zeigen",
  "demo.sampleStep": "Abtastschrittweite δ",
  "demo.method": "Abtastverfahren",
  "demo.method.direct": "Brute Force",
  "demo.method.fd": "Vorwärtsdifferenzen",
  "demo.difference.steps.one": "{count} Schritt pro Segment.",
  "demo.difference.steps.other": "{count} Schritte pro Segment.",
  "demo.difference":
    "Größter Abstand zwischen den Punkten von Brute Force und Vorwärtsdifferenzen: {d} px.",

  // ─── the demo: affine invariance ─────────────────────────────────────────
  "demo.affine": "Affine Invarianz",
  "demo.affine.caption":
    "Transformieren Sie die Kontrollpunkte: Die Kurve der transformierten Punkte (breite Linie) ist die transformierte Kurve (gestrichelt).",
  "demo.affine.rotate": "Drehen (°)",
  "demo.affine.scaleX": "Skalieren x",
  "demo.affine.scaleY": "Skalieren y",
  "demo.affine.shear": "Scheren",
  "demo.affine.jump": "Zur Vorschau in der Abbildung ↑",
  "demo.affine.apply": "Auf die Abbildung anwenden",
  "demo.affine.reset": "Transformation zurücksetzen",
  "demo.affine.overlay": "bewegte Kurve = Kurve der bewegten Punkte",
  "demo.affine.noCurve": "Fügen Sie Punkte hinzu, um eine Kurve zu erhalten.",
  "demo.affine.idle":
    "Bewegen Sie einen Schieberegler: Die Vorschau in der Abbildung bleibt, bis Sie die Transformation anwenden oder zurücksetzen.",
  "demo.affine.preview":
    "Vorschau in der Abbildung. Breite Linie: die Kurve der transformierten Punkte. Gestrichelt: die transformierten Abtastpunkte der ursprünglichen Kurve. Größte Abweichung: {d} px (nur Rundung).",

  // ─── the demo: export and import ─────────────────────────────────────────
  "demo.io": "Export & Import",
  "demo.export.legend": "Abbildung für Folien und Handouts",
  "demo.export.clean": "Sauber: ohne Auswahl, Hover und Vorschau",
  "demo.export.background": "Hintergrund",
  "demo.export.background.light": "Hell",
  "demo.export.background.transparent": "Transparent",
  "demo.export.background.page": "Wie auf der Seite",
  "demo.export.scale": "PNG-Größe",
  "demo.export.svg": "SVG herunterladen",
  "demo.export.png": "PNG herunterladen",
  "demo.export.json": "Punkte herunterladen (JSON)",
  "demo.export.pngFailed": "Das PNG konnte nicht erzeugt werden: {detail}",
  "demo.import.file": "Punkte aus einer JSON-Datei importieren",
  "demo.import.paste": "… oder JSON einfügen",
  "demo.import.button": "Eingefügtes JSON importieren",
  "demo.import.pasted": "dem eingefügten Text",
  "demo.import.failed": "Import aus {source} nicht möglich: {error}. Ihre Punkte sind unverändert.",
  "demo.import.done.one":
    "{count} Punkt aus {source} importiert. „Rückgängig“ holt die vorigen zurück.",
  "demo.import.done.other":
    "{count} Punkte aus {source} importiert. „Rückgängig“ holt die vorigen zurück.",
  "io.json": "kein gültiges JSON ({detail})",
  "io.closed": '"closed" muss true oder false sein',
  "io.shape": 'erwartet wird ein Array von Punkten oder ein Objekt mit "points"',
  "io.pointsArray": '"points" muss ein Array sein',
  "io.tooMany": "zu viele Punkte (höchstens {max})",
  "io.point.count": "Punkt {i} muss genau 2 Zahlen haben, hat {n}",
  "io.point.shape": 'Punkt {i} muss [x, y] oder {"x": …, "y": …} sein',
  "io.point.notNumber": "Punkt {i} hat eine Koordinate, die keine Zahl ist",
  "io.point.notFinite": "Punkt {i} hat eine nicht endliche Koordinate",
  "io.point.range": "Punkt {i} liegt außerhalb des Bereichs (|Koordinate| ≤ {max})",

  // ─── the demo: glossary (trusted static markup) ──────────────────────────
  "demo.glossary": "Glossar: Begriffe, die je nach Quelle Verschiedenes bedeuten",
  "glossary.open.term": "Offen, geklemmt, geschlossen",
  "glossary.open.html": `<p><strong>Hier und im Skript</strong> ist eine <em>offene</em> Kurve einfach nicht geschlossen: n Punkte
ergeben n − 3 Segmente, und die Kurve beginnt nahe P₁ und endet nahe P<sub>n−2</sub>, nicht in den Endpunkten.</p>
<p>In vielen Lehrbüchern (z. B. Hearn &amp; Baker, Rogers) hat ein <em>offener uniformer</em> B-Spline dagegen
mehrfache Endknoten, beginnt also <em>doch</em> in P₀ und endet in P<sub>m</sub>; in der CAD- und NURBS-Literatur
heißt das <em>geklemmt</em> (clamped). „Enden klemmen“ in dieser Demo erreicht die Interpolation der Enden auf die
Art des Skripts, durch Verdreifachen der Endpunkte: Die Kurve geht durch dieselben Endpunkte, ist aber nicht
dieselbe Kurve wie die mit geklemmten Knoten.</p>
<p><em>Geschlossene</em> (auch <em>periodische</em>) Kurven laufen ringsum: Die Indizes werden mod n genommen,
n Punkte ergeben n Segmente; das entspricht dem Wiederholen der ersten drei Punkte am Ende.</p>`,
  "glossary.knot.term": "Knoten",
  "glossary.knot.html": `<p>Das Skript nennt den <em>Verbindungspunkt</em> zweier Segmente auf der Kurve einen Knoten. In der
allgemeinen B-Spline-Theorie ist ein Knoten ein <em>Parameterwert</em> t<sub>i</sub> (ein Eintrag des
Knotenvektors); der Punkt Q(t<sub>i</sub>) heißt dann <em>Knotenpunkt</em>. Beide Bedeutungen sind
gebräuchlich; diese Demo markiert die Punkte auf der Kurve und beschriftet die Parameterwerte u = 0, 1, 2, ….</p>`,
  "glossary.segment.term": "Segment",
  "glossary.segment.html": `<p>Ein Segment ist das Stück der Kurve zwischen zwei aufeinanderfolgenden Knoten: ein kubisches Polynom.
Das Skript nummeriert die Segmente Q₃…Q<sub>m</sub> nach ihrem <em>letzten</em> Kontrollpunkt; andere Texte
zählen ab 0 oder nach dem ersten Kontrollpunkt. Die API der Bibliothek zählt k ab 0: k = i − 3, Segment k
verwendet P<sub>k</sub>…P<sub>k+3</sub>.</p>`,
  "glossary.controlPoint.term": "Kontrollpunkt und de-Boor-Punkt",
  "glossary.controlPoint.html": `<p>Dasselbe: die Punkte P<sub>i</sub>, die die Kurve formen. Texte der Computergrafik sagen Kontrollpunkte;
Texte des CAGD sagen oft de-Boor-Punkte, nach Carl de Boors Auswertungsalgorithmus; das Polygon durch sie ist
das Kontrollpolygon oder de-Boor-Polygon. Die Kontrollpunkte einer Bézier-Kurve sind etwas anderes: Jedes
B-Spline-Segment hat seine eigenen vier Bézier-Punkte (Ebenen → Bézier-Kontrollpunkte).</p>`,
  "glossary.uniform.term": "Uniform",
  "glossary.uniform.html": `<p><em>Uniform</em> heißt gleichabständige Knoten: t<sub>i+1</sub> = t<sub>i</sub> + 1, daher verwendet jedes
Segment dieselbe Matrix M<sub>BS</sub> und dieselben Blending-Funktionen. <em>Nicht-uniforme</em> B-Splines (und
NURBS) erlauben jeden nicht fallenden Knotenvektor. Manche Bücher schreiben „uniform periodisch“ für das, was
hier einfach „uniform“ heißt, und „offen uniform“ für uniform mit mehrfachen Endknoten (siehe Offen, geklemmt,
geschlossen).</p>`,
  "glossary.order.term": "Ordnung und Grad",
  "glossary.order.html": `<p>Der Index 4 in B<sub>i,4</sub> im Skript ist die <em>Ordnung</em> (die Zahl der Koeffizienten); die Polynome
haben den <em>Grad</em> 3. „Kubischer B-Spline“ und „B-Spline der Ordnung 4“ sind dasselbe.</p>`,

  // ─── the demo's link and saved session: what is not read, what is not written ─
  "demo.state.points":
    "die Punkte (Paare x,y von einfachen Dezimalzahlen innerhalb ±{max}, 1 bis {count}; Ihre Figur ist unverändert)",
  "demo.state.repeated":
    "der Schlüssel {key}, {count}-mal angegeben (keiner der Werte wird verwendet)",
  "demo.state.knotSpans":
    "die Knoten (jedes Intervall ist 0 oder mindestens {min}: ein kürzeres lässt sich nicht zeichnen; Ihre Figur ist unverändert)",
  "demo.state.noPoints": "eine Figur ohne Punkte",
  "demo.state.withoutPoints":
    "{keys} (ein Link ohne Punkte öffnet nur lesson= und lang=; Ihre Figur ist unverändert)",
  "demo.state.field": "der Wert {key}={value}",
  "demo.state.encoding": "{key}= (kein URL-kodierter Text)",
  "demo.state.tooMany": "{count} Punkte, mehr als die {max}, die ein Link fasst",
  "demo.state.far": "P{index} außerhalb ±{max}",
  "demo.state.notSaved":
    "Nicht gespeichert und nicht im Link: {problems}. Die zuletzt gespeicherte Figur bleibt erhalten; machen Sie die letzte Änderung rückgängig, um wieder zu speichern.",

  // ─── the view and the lesson's figure ──────────────────────────────────────
  "view.fit": "Alles zeigen",
  "view.design": "Die Ansicht zeigt den Entwurfsbereich der Figur: Alle Punkte liegen darin.",
  "view.all":
    "Die Ansicht zeigt jetzt alle {count} Punkte; „Alles zeigen“ kehrt zum Entwurfsbereich zurück, sobald sie wieder darin liegen.",
  "view.far":
    "Die importierten Punkte reichen bis {where}, weit außerhalb der Figur von {size}: Die Ansicht wurde angepasst, um alle zu zeigen. Prüfen Sie die Koordinaten, falls das nicht gemeint war.",
  "view.importFitted":
    "Einige importierte Punkte lagen außerhalb der Figur: Die Ansicht wurde angepasst, um alle zu zeigen.",
  "view.controlPointsFitted":
    "Einige dieser Kontrollpunkte lagen außerhalb der Figur: Die Ansicht wurde angepasst, sodass alle zu sehen sind.",
  "view.affineFitted":
    "Die abgebildeten Punkte haben die Figur verlassen: Die Ansicht wurde angepasst, um alle zu zeigen.",
  "lesson.changed":
    "Die Figur ist jetzt Ihre: Der Text oben beschreibt sie so, wie die Lektion sie angelegt hat, und „Die Figur dieser Lektion zurücksetzen“ stellt das wieder her.",
  "lesson.tooFew":
    "Die Figur hat jetzt {count} Punkte, zu wenige für eine Kurve (4 für eine offene, 3 für eine geschlossene): Der Text oben beschreibt die eigene Figur der Lektion. Fügen Sie Punkte hinzu oder setzen Sie die Figur der Lektion zurück.",
};
