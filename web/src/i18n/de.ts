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
  "speed.rate": "Millionen Punkte/s",
  "speed.bar": "Zeit, relativ",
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
};
