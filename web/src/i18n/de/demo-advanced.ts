/**
 * The German strings of one part of the demo's own panels (#9, advanced mode: the panel “Beyond
 * the notes” (general degree, knot vectors, weights, de Boor, knot insertion, interpolation) and
 * the exact-circle lesson): every key of `en/demo-advanced.ts`, with the same `{parameters}`. One
 * of the parts `de/demo.ts` joins.
 * @module
 */
import type { DemoAdvancedKey } from "../en/demo-advanced.js";

export const demoDeAdvanced: Readonly<Record<DemoAdvancedKey, string>> = {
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
  "advanced.knots.some":
    "Die Grafik zeigt jede {stride}. der {count} Basisfunktionen (N₀, {last}, …) und die des gewählten Punkts: alle wären eine geschlossene Fläche.",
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
  "advanced.weights.invalid":
    "Ein Gewicht ist eine Zahl von {min} bis {max}: Diese wird nicht verwendet (die Kurve behält ihr bisheriges Gewicht).",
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
  "advanced.interp.more": "… {count} weitere Datenpunkte (die Tabelle zeigt die ersten {shown})",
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
  "advanced.io.ignored": "Ignoriert: {problems}.",
  "advanced.lesson.circle1":
    "Keine polynomiale Kurve ist ein exakter Kreis, wohl aber eine rationale. Diese Kurve hat den Grad 2, neun Kontrollpunkte auf einem Quadrat um den Mittelpunkt (P₀ = P₈), die Knoten 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4 (ein doppelter Knoten bei jedem Viertel) und die Gewichte 1, √½, 1, √½, …: Jedes Viertel ist der Kegelschnittbogen Q(u) = (w₀N₀P₀ + w₁N₁P₁ + w₂N₂P₂)/(w₀N₀ + w₁N₁ + w₂N₂).",
  "advanced.lesson.circle2":
    "Jeder Punkt hat bis auf Rundung denselben Abstand vom Mittelpunkt. Ändern Sie das Gewicht einer Ecke (wählen Sie sie, dann „Gewicht von P1“ unter Über das Skript hinaus): schwerer, und der Bogen wölbt sich zur Ecke; leichter, und er flacht ab; Gewicht 1 ergibt eine gewöhnliche Parabel.",
  "advanced.lesson.circle3":
    "Die de-Boor-Konstruktion ist eingeschaltet: Drücken Sie Abspielen, oder gehen Sie ihre zwei Stufen schrittweise durch. An den doppelten Knoten ist die Kurve nur C¹: Ihr Krümmungskamm ist auf dem Kreis konstant.",
};
