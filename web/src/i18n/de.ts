/**
 * The German strings (complete: every key of `en.ts`).
 * @module
 */
import type { StringKey } from "./en.js";

export const de: Readonly<Record<StringKey, string>> = {
  "language.name": "Deutsch",
  // ── Die Studierenden-Hälfte von #11: Zeichnen, Vorwärtsdifferenzen, Tempo, Herleitung, Übungen ──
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
  // ── #9 advanced mode: the figure's words for general curves ──────────────────
  "advanced.figure.dataHandle": "Datenpunkt D{index} bei ({x}, {y})",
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
  "advanced.knots.vector": "t = ({knots}); Definitionsbereich [{start}, {end}]",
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
  "advanced.readout": "u = {u} · Intervall {span} · Q = ({x}, {y})",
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
