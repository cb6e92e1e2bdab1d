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
};
