/**
 * The German strings of one part of the demo's own panels (the student half of #11: the panels on
 * plotting (brute force), forward differences, speed, the derivation of d, and the exercises):
 * every key of `en/demo-classroom.ts`, with the same `{parameters}`. One of the parts `de/demo.ts`
 * joins.
 * @module
 */
import type { DemoClassroomKey } from "../en/demo-classroom.js";

export const demoDeClassroom: Readonly<Record<DemoClassroomKey, string>> = {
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
    "Aktivieren Sie „Die Gewichte 1/6, 4/6, 1/6 des Knotens in der Figur zeigen“ im Herleitungsfeld. Für das gewählte Segment Q₄ (i = 4) ist es Pᵢ₋₂.",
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
    "Stellen Sie „Schrittweite Δu“ auf „1 (ein Segment)“ und drücken Sie „Vor ▶“: u geht zum nächsten Knoten. Lesen Sie dann die Gewichte ab.",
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
    "Schalten Sie „Geschlossene Kurve“ ein, wählen Sie Punkte aus und löschen Sie sie, bis drei übrig sind.",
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
    "„Enden klemmen“ verdreifacht den ersten und den letzten Punkt.",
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
    "Bewegen Sie einen Schieberegler im Feld Affine Invarianz, vergleichen Sie die beiden Kurven und drücken Sie dann „Auf die Abbildung anwenden“.",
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
    "Der Mittelpunkt ist (320; 180). Bewegen Sie den Parameter-Schieberegler und lesen Sie Q in der Anzeige darunter ab: Rechnen Sie √((x − 320)² + (y − 180)²) bei mehreren u aus und vergleichen Sie.",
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
};
