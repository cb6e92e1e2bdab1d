/**
 * The German strings of the teaching demo's own panels (complete: every key of `demo-en.ts`,
 * the same `{parameters}`); the figure's and the element's are in `de.ts`. The terms of `de.ts`.
 * @module
 */
import type { DemoStringKey } from "./demo-en.js";

export const demoDe: Readonly<Record<DemoStringKey, string>> = {
  // ─── the language itself ──────────────────────────────────────────────────
  "language.name": "Deutsch",
  "number.listSeparator": "; ",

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
  "demo.attributes": "Die Attribute des Elements <bspline-demo>, mit Live-Beispielen",
  "demo.footer":
    "Folgt dem Vorlesungsskript „Uniform cubic B-splines“ (nach Foley & van Dam). Die Kurvenmathematik läuft in Rust, kompiliert zu WebAssembly.",
  "demo.failed": "Die Demo konnte nicht starten: {detail}",
  "demo.loading": "Der WebAssembly-Kern wird geladen …",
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

  // ── #9 advanced mode: the demo's panel "Beyond the notes" ────────────────────
  "advanced.heading": "Über das Skript hinaus",
  "advanced.layer.deBoor": "de-Boor-Konstruktion",
  "advanced.toggle": "Erweiterter Modus",
  "advanced.offNote":
    "Das Skript endet bei uniformen kubischen Kurven. Der erweiterte Modus ergänzt beliebige Grade, Knotenvektoren und Gewichte (NURBS), den Algorithmus von de Boor, das Einfügen von Knoten und die Interpolation. Die Lektionen bleiben bei der Kurve des Skripts.",
  "advanced.intro":
    "Ändern Sie Grad, Knoten und Gewichte der Kurve: Jede Änderung ist ein Rückgängig-Schritt. Die Abbildung färbt jedes nichtleere Knotenintervall und nennt es nach seinem letzten Kontrollpunkt P_i Q_i, wie das Skript.",
  "advanced.degree": "Grad",
  "advanced.degree.option": "{degree}",
  "advanced.presets": "Knotenvektor",
  "advanced.preset.uniform": "Uniform",
  "advanced.preset.clamped": "Geklemmt",
  "advanced.preset.bezier": "Bézier (n = Grad + 1)",
  "advanced.preset.circle": "Exakter Kreis",
  "advanced.preset.bezierCount":
    "Eine einzelne Bézierkurve hat den Grad n − 1: Mit {points} Punkten ist das hier mehr als 7. Löschen Sie Punkte, bis es höchstens {max} sind.",
  "advanced.preset.bezierDone":
    "Bézier: {points} Punkte, Grad {degree}, geklemmte Knoten. Die Kurve ist die Bézierkurve des Polygons (vergleichen Sie die Ebene „Bézierkurve desselben Polygons“).",
  "advanced.preset.circleDone":
    "Der exakte Kreis: ein quadratischer rationaler B-Spline durch P₀ = P₈, mit dem Gewicht √½ an den Ecken. Jeder seiner Punkte ist 140 vom Mittelpunkt entfernt.",
  "advanced.hiddenNote":
    "Diese Kurve ist nicht die uniforme kubische Kurve ihrer Punkte aus dem Skript. Deshalb sind die Bereiche für jene Kurve (Q(t) als gewichtete Summe, Mischfunktionen, Matrixgleichung, affine Invarianz) ausgeblendet, und die Abbildung lässt die konvexen Hüllen und die gewichtete Summe weg. Rückgängig, oder Grad 3 mit uniformen Knoten und Gewichten 1, bringt sie zurück.",
  "advanced.noCurve": "Noch keine Kurve: Fügen Sie Kontrollpunkte hinzu.",
  "advanced.knots.heading": "Knoten und Basisfunktionen",
  "advanced.knots.caption":
    "Die Basisfunktionen N_{i,p} über den ganzen Knotenbereich; schattiert: der Definitionsbereich [t_p, t_n], in dem die Kurve liegt. Ziehen Sie einen Knoten, oder fokussieren Sie ihn und benutzen Sie die Pfeiltasten (Umschalt: größere Schritte), Pos1 und Ende (auf einen Nachbarn: Ein mehrfacher Knoten senkt dort die Stetigkeit).",
  "advanced.knots.line": "Knotenvektor",
  "advanced.knots.plot": "Basisfunktionen vom Grad {degree} über den Knoten {knots}",
  "advanced.knots.knot": "Knoten t{index}",
  "advanced.knots.value": "t{index} = {value}, Vielfachheit {multiplicity}",
  "advanced.knots.vector": "t = ({knots}), Definitionsbereich [{start}; {end}]",
  "advanced.knots.closed":
    "Eine geschlossene Kurve hat periodische Knoten (uniform, ringsum fortgesetzt): Öffnen Sie die Kurve, um ihren Knotenvektor zu bearbeiten.",
  "advanced.knots.interpolation":
    "Die interpolierende Kurve ist die uniforme kubische Kurve des Skripts: Ihre Knoten sind uniform.",
  "advanced.knots.tooFew": "Grad {degree} braucht mindestens {needed} Kontrollpunkte.",
  "advanced.knots.rejected": "Nicht dorthin: {reason}",
  "advanced.knots.locked": "Diese Knoten lassen sich hier nicht ändern.",
  "advanced.knots.held":
    "t{index} liegt zwischen zwei gleichen Nachbarn: Verschieben Sie zuerst einen von ihnen.",
  "advanced.weights.heading": "Gewichte (NURBS)",
  "advanced.weights.formula":
    "Eine rationale Kurve: Q(u) = Σ wᵢ Nᵢ(u) Pᵢ / Σ wᵢ Nᵢ(u). Ein schwererer Punkt zieht die Kurve zu sich; lauter gleiche Gewichte ergeben den gewöhnlichen B-Spline.",
  "advanced.weights.label": "Gewicht von P{index}",
  "advanced.weights.none": "Wählen Sie einen Kontrollpunkt, um sein Gewicht einzustellen.",
  "advanced.weights.interpolation": "Die Datenpunkte einer Interpolation haben keine Gewichte.",
  "advanced.weights.reset": "Alle Gewichte 1",
  "advanced.weights.wasReset": "Jedes Gewicht ist wieder 1.",
  "advanced.weights.invalid": "Ein Gewicht muss eine positive Zahl sein.",
  "advanced.deBoor.heading": "Der Algorithmus von de Boor",
  "advanced.deBoor.caption":
    "Beim aktuellen Parameter u sind die p + 1 Kontrollpunkte seines Intervalls die Stufe 0; jede weitere Stufe teilt jede Strecke der vorigen im Verhältnis α = (u − tᵢ)/(tᵢ₊ₚ₊₁₋ᵣ − tᵢ), und der letzte Punkt ist Q(u). Das Kontrollkästchen „de-Boor-Konstruktion“ (Ebenen) zeigt sie; Abspielen bewegt u entlang der Kurve.",
  "advanced.deBoor.previous": "Vorige Stufe",
  "advanced.deBoor.next": "Nächste Stufe",
  "advanced.deBoor.all": "Alle Stufen",
  "advanced.deBoor.play": "Konstruktion abspielen",
  "advanced.deBoor.stop": "Konstruktion anhalten",
  "advanced.deBoor.level": "Stufe {level} von {degree}: {count} Punkte {points}.",
  "advanced.deBoor.done": "Stufe {degree} von {degree}: Q({u}) = {point}.",
  "advanced.deBoor.layerOff": "(Schalten Sie „de-Boor-Konstruktion“ ein, um sie zu sehen.)",
  "advanced.insert.heading": "Knoten einfügen",
  "advanced.insert.button": "Knoten einfügen",
  "advanced.insert.caption":
    "Bei u = {u}, dem aktuellen Parameter: ein Kontrollpunkt und ein Knoten mehr, dieselbe Kurve (Algorithmus von Boehm).",
  "advanced.insert.done":
    "Knoten u = {u} eingefügt: jetzt {points} Kontrollpunkte um dieselbe Kurve. Rückgängig nimmt ihn zurück.",
  "advanced.insert.before": "das Polygon vorher",
  "advanced.insert.failed":
    "Kein Knoten eingefügt: Das geht bei einer offenen Kurve aus Kontrollpunkten, und ein Knoten darf höchstens so oft vorkommen, wie der Grad angibt.",
  "advanced.interp.heading": "Interpolation",
  "advanced.interp.toggle": "Punkte interpolieren",
  "advanced.interp.caption":
    "Die Punkte werden zu Daten D₀…: Die Kurve geht durch jeden von ihnen (der uniforme kubische B-Spline mit natürlichen Enden, BSplineCurve.interpolate). Quadrate: ihre Kontrollpunkte; gepunktet: von jedem D_j zu P_{j+1}, dem Kontrollpunkt dahinter. Strichpunktiert: der Trick des Skripts, jeder Punkt verdreifacht: Auch er geht durch die Daten, verläuft aber gerade zwischen ihnen.",
  "advanced.interp.summary":
    "{data} Datenpunkte, {control} Kontrollpunkte. Abstand von D_j zu P_{j+1}: größter {max}, Mittel {mean}.",
  "advanced.interp.data": "Datenpunkt",
  "advanced.interp.control": "Kontrollpunkt",
  "advanced.interp.distance": "Abstand",
  "advanced.interp.tooFew":
    "Fügen Sie Datenpunkte hinzu: Die Kurve braucht mindestens 2 (geschlossen 3).",
  "advanced.interp.use": "Diese Kontrollpunkte übernehmen",
  "advanced.interp.used":
    "Die {count} Kontrollpunkte sind jetzt die Punkte der Abbildung: dieselbe Kurve, als B-Spline ihrer Kontrollpunkte.",
  "advanced.counts":
    "{points} Kontrollpunkte · Grad {degree} · {spans} Intervalle ({first}…{last})",
  "advanced.countsInterpolation":
    "{points} Datenpunkte · {control} Kontrollpunkte · {spans} Segmente",
  "advanced.readout": "u = {u} · Intervall {span} · Q = ({x}; {y})",
  "advanced.readoutValue": "u = {u}, Intervall {span}",
  "advanced.state.degree": "der Grad (eine ganze Zahl von 1 bis 7, erhalten: {value})",
  "advanced.state.knots": "die Knoten (eine Liste von Zahlen)",
  "advanced.state.weights": "die Gewichte (eine Liste positiver Zahlen)",
  "advanced.state.interpolate": "„interpolate“ (true oder false)",
  "advanced.state.curve": "Grad, Knoten und Gewichte ({reason})",
  "advanced.state.rejected": "Grad, Knoten und Gewichte (sie passen nicht zu diesen Punkten)",
  "advanced.state.ignored": "Aus dem Link oder der gespeicherten Sitzung ignoriert: {problems}.",

  // ─── the demo's link and saved session: what is not read, what is not written ─
  "demo.state.points":
    "die Punkte (Paare x,y von Zahlen innerhalb ±{max}, höchstens {count}; Ihre Figur ist unverändert)",
  "demo.state.field": "der Wert {key}={value}",
  "demo.state.encoding": "{key}= (kein URL-kodierter Text)",
  "demo.state.tooMany": "{count} Punkte, mehr als die {max}, die ein Link fasst",
  "demo.state.far": "P{index} außerhalb ±{max}",
  "demo.state.notSaved":
    "Nicht gespeichert und nicht im Link: {problems}. Die zuletzt gespeicherte Figur bleibt erhalten; machen Sie die letzte Änderung rückgängig, um wieder zu speichern.",
  "advanced.io.ignored": "Ignoriert: {problems}.",
  "advanced.lesson.circle1":
    "Keine polynomiale Kurve ist ein exakter Kreis, wohl aber eine rationale. Diese Kurve hat den Grad 2, neun Kontrollpunkte auf einem Quadrat um den Mittelpunkt (P₀ = P₈), die Knoten 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4 (ein doppelter Knoten bei jedem Viertel) und die Gewichte 1, √½, 1, √½, …: Jedes Viertel ist der Kegelschnittbogen Q(u) = (w₀N₀P₀ + w₁N₁P₁ + w₂N₂P₂)/(w₀N₀ + w₁N₁ + w₂N₂).",
  "advanced.lesson.circle2":
    "Jeder Punkt hat bis auf Rundung denselben Abstand vom Mittelpunkt. Ändern Sie das Gewicht einer Ecke (wählen Sie sie, dann „Gewicht von P1“ unter Über das Skript hinaus): schwerer, und der Bogen wölbt sich zur Ecke; leichter, und er flacht ab; Gewicht 1 ergibt eine gewöhnliche Parabel.",
  "advanced.lesson.circle3":
    "Die de-Boor-Konstruktion ist eingeschaltet: Drücken Sie Abspielen, oder gehen Sie ihre zwei Stufen schrittweise durch. An den doppelten Knoten ist die Kurve nur C¹: Ihr Krümmungskamm ist auf dem Kreis konstant.",
  // ─── the student half of #11: plotting, forward differences, speed, derivation, exercises ───
  "plotting.heading": "Zeichnen: Brute Force, wie im Skript",
  "plotting.intro":
    "Das Skript zeichnet jedes Segment, indem es x(t) und y(t) bei t = 0, δ, 2δ, … auswertet und die Punkte mit MoveTo/LineTo verbindet. Bei grober Schrittweite sieht man die Kanten des Polygonzugs über der exakten Kurve.",
  "plotting.polyline": "Abtastpunkte mit Linien verbinden (MoveTo/LineTo)",
  "plotting.method": "Auswerten mit",
  "plotting.method.direct": "Brute Force (jeder Punkt für sich)",
  "plotting.method.fd": "Vorwärtsdifferenzen",
  "plotting.steps": "Schrittweite δ",
  "plotting.loop": "Die Schleife über t",
  "plotting.loop.robust": "Die der Bibliothek: t = j / n, am Ende genau 1",
  "plotting.loop.notes": "Die des Skripts: t += δ, in Gleitkommazahlen",
  "plotting.code.notes": "Die Schleife des Skripts",
  "plotting.code.robust": "Die Schleife der Bibliothek (sample)",
  "plotting.facts.runs":
    "Mit δ = {delta} läuft die Schleife des Skripts {runs}-mal; ihre letzten Werte von t sind {tail}, und sie endet bei t = {exit}.",
  "plotting.facts.notWhole":
    "1/δ ist keine ganze Zahl, also trifft kein Schritt t = 1, und das Ende jedes Segments fehlt; die Bibliothek nimmt stattdessen n = round(1/δ) = {n} Schritte von {step}.",
  "plotting.facts.exact":
    "δ ist ein Binärbruch, in Gleitkommazahlen exakt: Die Schleife läuft {intended}-mal und endet genau bei t = 1.",
  "plotting.facts.lost":
    "Exakt gerechnet liefe sie {intended}-mal: Durch Rundung schießt t über 1 hinaus, also wird t = 1, der Knoten am Ende jedes Segments, nie gezeichnet (die Ringe in der Figur). Das nächste Segment beginnt dort mit MoveTo, also hat der Polygonzug vor jedem Knoten eine Lücke.",
  "plotting.facts.short":
    "Ihr letztes t ist {last}, knapp unter 1: Der Endpunkt wird gezeichnet, aber nur dank glücklicher Rundung.",
  "plotting.facts.robust":
    "Die Schleife der Bibliothek läuft {runs}-mal (n = {n}) und endet genau bei t = 1.",
  "plotting.lost.label": "verloren: t = 1",
  "plotting.legend.notes":
    "In der Figur: die Schleife des Skripts, der Polygonzug jedes Segments ab seinem MoveTo; Ringe markieren die verlorenen Punkte.",
  "plotting.legend.robust":
    "In der Figur: die Abtastpunkte, mit Linien verbunden (dunkel), über der exakten Kurve.",
  "differences.heading": "Vorwärtsdifferenzen, mit Zahlen",
  "differences.intro":
    "Brute Force multipliziert bei jedem Abtastpunkt. Vorwärtsdifferenzen gewinnen den nächsten Wert aus dem letzten, nur durch Additionen. Für f(t) = a t³ + b t² + c t + d (jede Koordinate eines Segments) lauten die Differenzen bei Schrittweite δ:",
  "differences.atZero": "Bei t = 0 sind das die Startwerte:",
  "differences.step":
    "Man beginnt mit f₀, Δf₀, Δ²f₀ und Δ³f; danach ist jeder Schritt drei Additionen:",
  "differences.none":
    "Fügen Sie Punkte hinzu, um eine Kurve zu erhalten: Die Zahlen werden für eines ihrer Segmente berechnet.",
  "differences.segment":
    "{segment} bei δ = 1/{n} = {delta}, mit a = {a}, b = {b}, c = {c}, d = {d} (x, y). Wählen Sie ein anderes Segment, um seine Zahlen zu sehen.",
  "differences.start.caption": "Die Startwerte, einmal pro Segment",
  "differences.formula": "Formel",
  "differences.axis": "Koordinate",
  "differences.steps.caption":
    "Schritt für Schritt für {axis} (Δ³f = {d3} durchgehend): Jede Zeile ist die Zeile darüber plus ihr rechter Nachbar.",
  "differences.library": "Bibliothek (Horner)",
  "differences.skipped": "… dieselben drei Additionen in jeder Zeile …",
  "differences.check":
    "Größte Abweichung von den Horner-Werten der Bibliothek in dieser Tabelle: {worst} (nur Rundung).",
  "speed.heading": "Tempo: gezählt und gemessen",
  "speed.intro":
    "Wie viel Arbeit ist ein Abtastpunkt? Die Operationen unten werden gezählt, indem jedes Verfahren mit einer zählenden Arithmetik läuft (x und y zusammen; das t = j/n der Schleife selbst zählt nicht).",
  "speed.ops.caption": "Operationen pro Abtastpunkt (x und y)",
  "speed.ops.method": "Verfahren",
  "speed.ops.perSegment": "einmal pro Segment",
  "speed.ops.setUp": "{mul} ×, {add} +",
  "speed.method.brute-force": "Brute Force (das Skript: a·t·t·t + …)",
  "speed.method.horner": "Horner: ((a·t + b)·t + c)·t + d",
  "speed.method.forward-differences": "Vorwärtsdifferenzen",
  "speed.method.de-casteljau": "de Casteljau auf der Bézier-Form",
  "speed.short.brute-force": "Brute Force",
  "speed.short.horner": "Horner",
  "speed.short.forward-differences": "Vorwärtsdifferenzen",
  "speed.short.de-casteljau": "de Casteljau",
  "speed.ops.note":
    "Berechnet man t² und t³ einmal für x und y, braucht Brute Force nur 8 Multiplikationen. Operationen zählen heißt nicht, sie zu messen: Speicherzugriffe kosten auch, wie die Messung zeigt.",
  "speed.run": "Auf diesem Gerät messen",
  "speed.stop": "Messung anhalten",
  "speed.progress": "Messe … {done} von {total} Verfahren (die Seite bleibt bedienbar).",
  "speed.caption":
    "Gemessen auf diesem Gerät, gerade eben: {points} Punkte pro Verfahren, Median aus 5 Läufen. Kürzere Balken sind schneller; die Zeiten schwanken von Lauf zu Lauf.",
  "speed.time": "Zeit",
  "speed.rate": "Mio. Punkte/s",
  "speed.bar": "relativ",
  "speed.where.wasm": "WASM-Kern",
  "speed.where.js": "JavaScript",
  "speed.stopped": "Angehalten. Die Balken zeigen die bisher gemessenen Verfahren.",
  "speed.done": "Fertig: {cases} Verfahren auf diesem Gerät gemessen.",
  "speed.failed": "Die Messung ist fehlgeschlagen: {message}",
  "derivation.heading": "Woher d kommt: die Herleitung zum Ausprobieren",
  "derivation.intro":
    "Jedes Segment ist Q(t) = a t³ + b t² + c t + d, also Q′(t) = 3a t² + 2b t + c und Q″(t) = 6a t + 2b. Die vier Stetigkeitsbedingungen des Skripts legen die Ableitungen an beiden Enden fest (korrigiert wie in der Lektion):",
  "derivation.free":
    "d kommt in keiner von ihnen vor: Sie legen a, b und c fest und lassen d frei. Verschieben Sie d, und das gewählte Segment gleitet als Ganzes (gestrichelt in der Figur); seine Tangenten an beiden Enden bleiben genau die des echten Segments, aber es trifft seine Nachbarn nicht mehr.",
  "derivation.shiftX": "d verschieben: x",
  "derivation.shiftY": "y",
  "derivation.pin": "d festlegen (die Bedingung des Skripts)",
  "derivation.none":
    "Fügen Sie Punkte hinzu, um eine Kurve zu erhalten, und wählen Sie ein Segment.",
  "derivation.pinned":
    "{segment}: d = {d}, festgelegt durch die Bedingung des Skripts. Bewegen Sie einen Schieberegler, um d freizugeben.",
  "derivation.sliding":
    "{segment} mit d = {d} statt {pinned}: Q′ ist am Anfang immer noch {start}, am Ende immer noch {end} (die Pfeile in der Figur), aber beide Übergänge liegen jetzt {gap} px auseinander. Legen Sie d fest, um die Kurve wieder zu schließen.",
  "derivation.shifted.label": "{segment} mit verschobenem d",
  "derivation.condition":
    "Das Skript wählt den Anfang des Segments: Pᵢ₋₂, der Kontrollpunkt am Knoten tᵢ, zieht 4-mal so stark wie seine Nachbarn auf beiden Seiten:",
  "derivation.weights": "Die Gewichte 1/6, 4/6, 1/6 des Knotens in der Figur zeigen",
  "derivation.pull.hint":
    "Ziehen Sie Pᵢ₋₃, Pᵢ₋₂ oder Pᵢ₋₁ des gewählten Segments (oder bewegen Sie ihn mit den Pfeiltasten) und vergleichen Sie, wie weit sich der Knoten bewegt.",
  "derivation.pull":
    "Sie haben {point} um {moved} px bewegt; der Knoten {at} hat sich um {knot} px bewegt: {ratio} davon.",
  "exercises.heading": "Übungen",
  "exercises.hint": "Tipp",
  "exercises.hideHint": "Tipp ausblenden",
  "exercises.done": "Erledigt",
  "exercises.todo": "Noch nicht erledigt",
  "exercises.solved": "Übung erledigt: {task}",
  "exercises.progress":
    "{done} von {total} in dieser Lektion erledigt · {all} von {allTotal} insgesamt",
  "exercises.reset": "Die Übungen dieser Lektion neu beginnen",
  "exercises.check": "Prüfen",
  "exercises.wrong": "Noch nicht: versuchen Sie es noch einmal.",
  "exercise.draftsman.four.task":
    "Ziehen Sie einen Punkt so, dass sich genau vier Segmente ändern.",
  "exercise.draftsman.four.hint":
    "Ein Punkt gehört zu jedem Segment, unter dessen vier Punkten er ist. Wählen Sie zuerst einen Punkt: Die hervorgehobenen Segmente sind die, die er ändert.",
  "exercise.draftsman.four.done":
    "Pᵢ gehört zu Qᵢ, Qᵢ₊₁, Qᵢ₊₂ und Qᵢ₊₃: vier Segmente, mehr kann ein Punkt nicht ändern.",
  "exercise.draftsman.one.task": "Bewegen Sie jetzt einen Punkt, der nur ein Segment ändert.",
  "exercise.draftsman.one.hint": "Versuchen Sie eines der beiden Enden des Kontrollpolygons.",
  "exercise.draftsman.one.done": "P₀ gehört nur zu Q₃, und Pₘ nur zu Qₘ.",
  "exercise.segments.six.task":
    "Geben Sie der offenen Kurve genau sechs Segmente. Wie viele Kontrollpunkte braucht das?",
  "exercise.segments.six.hint":
    "m + 1 Punkte ergeben m − 2 Segmente: Klicken Sie auf eine freie Stelle der Figur, um einen Punkt hinzuzufügen.",
  "exercise.segments.six.done": "Neun Punkte P₀…P₈ (m = 8) ergeben die sechs Segmente Q₃…Q₈.",
  "exercise.segments.which.task":
    "Wählen Sie das Segment, das durch P₂, P₃, P₄ und P₅ bestimmt ist.",
  "exercise.segments.which.hint":
    "Qᵢ ist durch Pᵢ₋₃ … Pᵢ bestimmt: Welches i endet mit P₅? Klicken Sie das Segment an oder wählen Sie es in der Segmentliste.",
  "exercise.segments.which.done": "Q₅: Sein letzter Kontrollpunkt gibt ihm den Namen.",
  "exercise.matrix.d.task":
    "Verschieben Sie d im Herleitungsfeld und beobachten Sie die Tangenten an beiden Enden; legen Sie d dann wieder fest.",
  "exercise.matrix.d.hint":
    "Bewegen Sie die Schieberegler „d verschieben“ (unter der Matrixgleichung) und drücken Sie dann „d festlegen“.",
  "exercise.matrix.d.done":
    "Die vier Bedingungen erwähnen d nie: Jedes d erhält die Ableitungen an den Enden. Erst Q(0) = (Pᵢ₋₃ + 4Pᵢ₋₂ + Pᵢ₋₁)/6 legt es fest, und dann schließen die Segmente aneinander an.",
  "exercise.matrix.pull.task":
    "Zeigen Sie die Gewichte des Knotens und ziehen Sie den Kontrollpunkt, der viermal so stark zieht.",
  "exercise.matrix.pull.hint":
    "Aktivieren Sie „Die Gewichte … des Knotens zeigen“ im Herleitungsfeld. Für das gewählte Segment Q₄ (i = 4) ist es Pᵢ₋₂.",
  "exercise.matrix.pull.done":
    "Der Knoten hat sich um 4/6 des Wegs von Pᵢ₋₂ bewegt: das mittlere Gewicht von 1, 4, 1.",
  "exercise.blending.equal.task": "Finden Sie ein t, bei dem Bᵢ₋₂ und Bᵢ₋₁ gleich sind.",
  "exercise.blending.equal.hint":
    "Halten Sie an, bewegen Sie dann den Parameter-Schieberegler (oder ziehen Sie Q(u) an der Kurve entlang) und beobachten Sie die Gewichte.",
  "exercise.blending.equal.done":
    "Bei t = ½ sind beide 23/48: Die beiden mittleren Funktionen sind Spiegelbilder voneinander.",
  "exercise.blending.knot.task":
    "Setzen Sie den Cursor genau auf einen Knoten. Welche Gewichte bekommen die vier Punkte dort?",
  "exercise.blending.knot.hint":
    "Stellen Sie die Schrittweite auf „1 (ein Segment)“ und drücken Sie Schritt ▶, oder Bild ab auf dem Schieberegler.",
  "exercise.blending.knot.label": "Die Gewichte an einem Knoten",
  "exercise.blending.knot.quarters": "1/4, 1/4, 1/4, 1/4",
  "exercise.blending.knot.141": "1/6, 4/6, 1/6, 0",
  "exercise.blending.knot.halves": "0, 1/2, 1/2, 0",
  "exercise.blending.knot.done":
    "1/6, 4/6, 1/6 und 0: An einem Knoten zählen nur drei Punkte, der mittlere viermal so viel.",
  "exercise.plotting.facets.task":
    "Machen Sie die Kanten deutlich: Zeichnen Sie den Polygonzug mit nur zwei Linien pro Segment.",
  "exercise.plotting.facets.hint":
    "Im Brute-Force-Feld: δ = 0,5, und die Abtastpunkte mit Linien verbinden.",
  "exercise.plotting.facets.done": "δ = 0,5: drei Abtastpunkte pro Segment, zwei gerade Linien.",
  "exercise.plotting.count.task":
    "Wie oft läuft die Schleife des Skripts for (t = 0; t <= 1; t += δ) für δ = 0,05?",
  "exercise.plotting.count.hint":
    "Wählen Sie im Brute-Force-Feld die Schleife „des Skripts“ und δ = 0,05: Es zählt für Sie.",
  "exercise.plotting.count.label": "Anzahl der Durchläufe",
  "exercise.plotting.count.done":
    "20, nicht 21: Nach 20 Additionen ist t = 1.0000000000000002 > 1, also wird t = 1, der Knoten, nie gezeichnet.",
  "exercise.plotting.forward.task":
    "Berechnen Sie die Abtastpunkte mit Vorwärtsdifferenzen und vergleichen Sie sie mit Brute Force.",
  "exercise.plotting.forward.hint":
    "Wählen Sie „Vorwärtsdifferenzen“ unter Abtastverfahren (oder im Brute-Force-Feld).",
  "exercise.plotting.forward.done":
    "Der größte Abstand zwischen den beiden Punktmengen ist Rundungsfehler: dieselben Punkte, nur durch Additionen.",
  "exercise.closed.count.task": "Schließen Sie die Kurve und zählen Sie ihre Segmente.",
  "exercise.closed.count.hint":
    "Aktivieren Sie „Geschlossene Kurve“ und zählen Sie die Farben, oder lesen Sie die Zählzeile.",
  "exercise.closed.count.label": "Segmente",
  "exercise.closed.count.done":
    "Eine geschlossene Kurve mit n Punkten hat n Segmente: Die Indizes laufen im Kreis.",
  "exercise.closed.three.task": "Bilden Sie eine geschlossene Kurve aus nur drei Kontrollpunkten.",
  "exercise.closed.three.hint":
    "Wählen Sie bei eingeschalteter „Geschlossener Kurve“ Punkte aus und löschen Sie sie, bis drei übrig sind.",
  "exercise.closed.three.done":
    "Drei Punkte sind das Minimum für eine geschlossene Kurve: drei Segmente.",
  "exercise.interpolation.through.task":
    "Lassen Sie die Kurve durch P₁ laufen, ohne P₁ zu bewegen.",
  "exercise.interpolation.through.hint": "Wählen Sie P₁ und drücken Sie „Punkt verdreifachen“.",
  "exercise.interpolation.through.done":
    "Mit P₁ dreimal ist der Knoten dazwischen (P₁ + 4P₁ + P₁)/6 = P₁.",
  "exercise.interpolation.ends.task":
    "Lassen Sie die Kurve bei P₀ beginnen und beim letzten Punkt enden.",
  "exercise.interpolation.ends.hint":
    "„Enden einspannen“ verdreifacht den ersten und den letzten Punkt.",
  "exercise.interpolation.ends.done":
    "Eingespannt: Jedes Ende ist ein dreifacher Punkt, also erreicht die Kurve es.",
  "exercise.properties.hull.task":
    "Ziehen Sie Punkte so, dass das gewählte Segment die konvexe Hülle seiner vier Punkte verlässt. Es geht nicht: Warum?",
  "exercise.properties.hull.hint":
    "Ziehen Sie einen seiner vier Punkte beliebig weit und beobachten Sie die schattierte Hülle; denken Sie dann an die Basisfunktionen.",
  "exercise.properties.hull.label": "Warum bleibt das Segment innen?",
  "exercise.properties.hull.straight": "Weil das Segment fast gerade ist",
  "exercise.properties.hull.weights":
    "Weil seine Gewichte nie negativ sind und sich zu 1 addieren: Jeder Punkt ist ein Mittel der vier",
  "exercise.properties.hull.figure": "Weil die Figur die Punkte auseinanderhält",
  "exercise.properties.hull.done":
    "Q(t) = Σ Bⱼ(t) Pⱼ mit Bⱼ ≥ 0 und Σ Bⱼ = 1 ist eine Konvexkombination: immer in der Hülle.",
  "exercise.properties.affine.task":
    "Wenden Sie eine affine Abbildung auf die Punkte an und prüfen Sie, dass die Kurve mit ihnen abgebildet wird.",
  "exercise.properties.affine.hint":
    "Bewegen Sie einen Schieberegler im Feld Affine Invarianz, vergleichen Sie die beiden Kurven und drücken Sie dann „Auf die Figur anwenden“.",
  "exercise.properties.affine.done":
    "Die Kurve der bewegten Punkte ist die bewegte Kurve: Die Gewichte hängen nicht davon ab, wo die Punkte liegen.",
  "exercise.bezier.degree.task":
    "Fügen Sie Punkte hinzu, bis die eine Bézierkurve Grad 9 hat. Welchen Grad haben die B-Spline-Segmente?",
  "exercise.bezier.degree.hint":
    "n Punkte ergeben eine Bézierkurve vom Grad n − 1: Fügen Sie drei Punkte hinzu.",
  "exercise.bezier.degree.done":
    "Zehn Punkte: Die Bézierkurve hat Grad 9, jedes B-Spline-Segment ist weiter kubisch.",
  "exercise.bezier.global.task":
    "Ziehen Sie P₃ und beobachten Sie beide Kurven. Welche ändert sich überall?",
  "exercise.bezier.global.hint":
    "Ziehen Sie P₃ weit weg und schauen Sie auf die beiden Enden der Figur.",
  "exercise.bezier.global.label": "Welche Kurve ändert sich überall?",
  "exercise.bezier.global.bspline": "Der B-Spline",
  "exercise.bezier.global.bezier": "Die Bézierkurve",
  "exercise.bezier.global.both": "Beide",
  "exercise.bezier.global.done":
    "Die Bézierkurve: Jeder Punkt gewichtet die ganze Kurve. Der B-Spline bewegt sich nur in den vier Segmenten von P₃.",
  "exercise.circle.radius.task": "Wie weit ist jeder Punkt dieser Kurve vom Mittelpunkt entfernt?",
  "exercise.circle.radius.hint":
    "Drücken Sie Abspielen und beobachten Sie den Abstand, oder vergleichen Sie die Kurve mit dem Kreis durch ihren ersten Punkt.",
  "exercise.circle.radius.label": "Jeder Punkt der Kurve ist",
  "exercise.circle.radius.nearly": "fast, aber nicht genau, gleich weit entfernt",
  "exercise.circle.radius.same": "genau gleich weit entfernt: Es ist ein Kreis",
  "exercise.circle.radius.depends": "an den Ecken des Quadrats näher",
  "exercise.circle.radius.done":
    "Genau gleich weit: Mit den Gewichten √½ an den Ecken ist jedes Viertel ein Kegelschnittbogen, ein Stück des Kreises. Eine Polynomkurve kommt nur nahe heran.",
  "exercise.circle.weight.task":
    "Geben Sie einer Ecke des Quadrats ein Gewicht von 1 oder mehr und beobachten Sie ihren Bogen.",
  "exercise.circle.weight.hint":
    "Wählen Sie einen Eckpunkt (ungerader Index: P₁, P₃, …) und ändern Sie sein Gewicht unter „Über das Skript hinaus“.",
  "exercise.circle.weight.done":
    "Gewicht 1 macht das Viertel zu einer Parabel; schwerere Gewichte ziehen den Bogen zur Ecke hin.",
  "view.fit": "Alles zeigen",
  "view.design": "Die Ansicht zeigt den Entwurfsbereich der Figur: Alle Punkte liegen darin.",
  "view.all":
    "Die Ansicht zeigt jetzt alle {count} Punkte; „Alles zeigen“ kehrt zum Entwurfsbereich zurück, sobald sie wieder darin liegen.",
  "view.far":
    "Die importierten Punkte reichen bis {where}, weit außerhalb der Figur von {size}: Die Ansicht wurde angepasst, um alle zu zeigen. Prüfen Sie die Koordinaten, falls das nicht gemeint war.",
  "view.importFitted":
    "Einige importierte Punkte lagen außerhalb der Figur: Die Ansicht wurde angepasst, um alle zu zeigen.",
  "view.affineFitted":
    "Die abgebildeten Punkte haben die Figur verlassen: Die Ansicht wurde angepasst, um alle zu zeigen.",
  "lesson.changed":
    "Die Figur ist jetzt Ihre: Der Text oben beschreibt sie so, wie die Lektion sie angelegt hat, und „Die Figur dieser Lektion zurücksetzen“ stellt das wieder her.",
  "lesson.tooFew":
    "Die Figur hat jetzt {count} Punkte, zu wenige für eine Kurve (4 für eine offene, 3 für eine geschlossene): Der Text oben beschreibt die eigene Figur der Lektion. Fügen Sie Punkte hinzu oder setzen Sie die Figur der Lektion zurück.",
};
