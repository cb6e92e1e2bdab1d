/**
 * The German lesson texts, by lesson id (see `../lesson-texts.ts` for what `source` means). Part of the
 * German the demo loads only when it shows German (`loadLocale` in `demo.ts`), with the
 * demo's German table.
 * @module
 */

import type { LessonTranslation } from "../lesson-texts.js";
import { demoDeAdvanced } from "./demo-advanced.js";

/** German lesson texts by lesson id. */
export const LESSONS_DE: Readonly<Record<string, LessonTranslation>> = {
  draftsman: {
    title: "Die Straklatte und lokale Kontrolle",
    source: "eff693e0",
    html: `<p>Eine Straklatte ist ein dünner, biegsamer Streifen, den Gewichte auf der Zeichnung in Form biegen. Sanft
gebogen, legt sie sich zu einer Kurve, deren Steigung <em>und</em> Krümmung sich ohne Sprünge ändern: Stetigkeit
der zweiten Ableitung (C²).</p>
<p>B-Spline-Kurven ahmen diese Glätte mit Stücken kubischer Polynome nach und bieten, was der Metallstreifen nicht
kann: <strong>lokale Kontrolle</strong>. <strong>P₄</strong> ist ausgewählt: Die hervorgehobenen Segmente sind die
einzigen, die er ändern kann. Ziehen Sie ihn (oder drücken Sie auf ihm die Pfeiltasten) und sehen Sie, wie der Rest
der Kurve stillhält.</p>`,
  },
  segments: {
    title: "Segmente, Knoten und die vier Punkte eines Segments",
    source: "2a9daece",
    html: `<p>Mit m + 1 Kontrollpunkten P₀…P<sub>m</sub> besteht die Kurve aus m − 2 kubischen Segmenten, benannt
Q₃…Q<sub>m</sub> nach ihrem letzten Kontrollpunkt. Das Segment Q<sub>i</sub> hängt von genau vier Punkten ab,
P<sub>i−3</sub>, P<sub>i−2</sub>, P<sub>i−1</sub>, P<sub>i</sub>, und läuft von t<sub>i</sub> bis
t<sub>i+1</sub>.</p>
<p>Wo Q<sub>i</sub> endet, beginnt Q<sub>i+1</sub>: Diese Verbindungsstelle ist ein <strong>Knoten</strong> (auf der
Kurve markiert). Das erste Segment Q₃ ist ausgewählt; seine vier Kontrollpunkte und ihre konvexe Hülle sind zu
sehen, und der Matrixbereich zeigt seine Koeffizienten. Jeder Punkt beeinflusst höchstens vier Segmente; jedes
Segment wird von nur vier Punkten beeinflusst.</p>`,
  },
  matrix: {
    title: "Die Basismatrix, hergeleitet aus den Stetigkeitsbedingungen",
    source: "692a2449",
    html: `<p>Im uniformen Fall ist t<sub>i+1</sub> = t<sub>i</sub> + 1, also ist jedes Segment ein kubisches Polynom im
lokalen t = t − t<sub>i</sub> ∈ [0, 1], mit seinen ersten beiden Ableitungen:</p>
<div class="formula" data-formula="polynomial"></div>
<p>Vier Bedingungen an den Enden des Segments legen a, b und c fest: Die Tangenten sind die Steigungen der Sehnen
P<sub>i−3</sub>P<sub>i−1</sub> und P<sub>i−2</sub>P<sub>i</sub>, die zweiten Ableitungen die Änderungen der Steigung
entlang des Polygons:</p>
<div class="formula" data-formula="conditions"></div>
<p>Aufgelöst ergeben sie a, b und c. Keine der Bedingungen enthält d; die Wahl
Q(0) = (P<sub>i−3</sub> + 4P<sub>i−2</sub> + P<sub>i−1</sub>)/6 ergibt d, die letzte Zeile [1 4 1 0]:</p>
<div class="formula" data-formula="solution"></div>
<div class="formula" data-formula="matrix-equation"></div>
<p class="typo"><strong>Druckfehler im Skript:</strong> Die Matrix dort hat die letzte Zeile [−1 4 1 0]; richtig ist
[1 4 1 0] (das d oben). Der Wortlaut der Bedingungen 3 und 4 verwechselt außerdem die Punkte („P<sub>i−2</sub> −
P<sub>i</sub>“) und die Reihenfolge der Differenz; die hier angegebenen Gleichungen (wie die Zeilen
„Condition 3/4“ des Skripts selbst) sind die richtigen.</p>
<p>Sehen Sie es sich im <a href="#derivation-panel">Bereich „Woher d kommt“</a> an: Verschiebt man d, gleitet Q₄
als Ganzes, seine Tangenten an den Enden unverändert, bis die zusätzliche Bedingung es festlegt; und im Knoten
zieht P<sub>i−2</sub> viermal so stark wie seine Nachbarn. Der Matrixbereich zeigt die Gleichung für das
ausgewählte Segment mit den konkreten Zahlen; ziehen Sie einen Punkt und sehen Sie, wie sie sich ändern.</p>`,
  },
  blending: {
    title: "Blending-Funktionen",
    source: "74a29d10",
    html: `<p>Ausmultipliziert schreibt [t³ t² t 1] · M<sub>BS</sub> das Segment als gewichtete Summe seiner vier
Punkte, mit einer Blending-Funktion pro Punkt:</p>
<div class="formula" data-formula="blending"></div>
<p class="typo"><strong>Druckfehler im Skript:</strong> Dort steht
<span data-formula="blending-printed">B<sub>i−1</sub> mit −3t</span>; richtig ist
<span data-formula="blending-correct">+3t</span> (sonst ergäben die vier zusammen nicht 1).</p>
<p>Die Gewichte sind nie negativ und ergeben zusammen immer 1. Drücken Sie <strong>Abspielen</strong>: Der Punkt
Q(t) wandert die Kurve entlang, und der Bereich zeigt die vier Gewichte; im unteren Diagramm ist das Gewicht jedes
Kontrollpunkts über der ganzen Kurve ein Hügel von vier Segmenten Breite.</p>`,
  },
  plotting: {
    title: "Zeichnen: Brute Force und Vorwärtsdifferenzen",
    source: "f8b6a756",
    html: `<p>Das Brute-Force-Verfahren des Skripts wertet x = a<sub>x</sub>t³ + b<sub>x</sub>t² + c<sub>x</sub>t +
d<sub>x</sub> (und y) in jedem Segment bei t = 0, δ, 2δ, … aus und verbindet die Punkte mit MoveTo/LineTo. Hier ist
δ = 0,25: Der Polygonzug (dunkel) ist über der exakten Kurve sichtbar kantig. Der
<a href="#brute-force-panel">Bereich „Zeichnen: Brute Force“</a> führt die Schleife des Skripts selbst aus,
<code>for (t = 0; t &lt;= 1; t += δ)</code>: Mit δ = 0,05 läuft sie in Gleitkommazahlen 20-mal statt 21-mal, und der
Knoten am Ende jedes Segments wird nie gezeichnet. Die Bibliothek zählt stattdessen t = j/n.</p>
<p><strong>Vorwärtsdifferenzen</strong> liefern dieselben Punkte mit drei Additionen pro Koordinate und Schritt,
nachdem f₀, Δf₀, Δ²f₀ und Δ³f einmal pro Segment berechnet sind:</p>
<div class="formula" data-formula="difference-step"></div>
<p>Der <a href="#differences-panel">Bereich „Vorwärtsdifferenzen, mit Zahlen“</a> leitet sie her und listet die
ersten Schritte für das ausgewählte Segment auf, mit den Zahlen zum Nachrechnen von Hand; wechseln Sie das
Verfahren, und der größte Abstand zwischen den beiden Punktmengen wird angezeigt (nur Rundungsfehler). Der
<a href="#speed-panel">Bereich „Tempo: gezählt und gemessen“</a> zählt die Operationen jedes Verfahrens und misst
sie auf Ihrem Gerät.</p>`,
  },
  closed: {
    title: "Geschlossene Kurven",
    variant: "Dieselbe Schleife zeigen: 4 Punkte mit „Geschlossene Kurve“",
    source: "1be3c6cb",
    html: `<p>Um die Kurve zu schließen, legt man die letzten drei Kontrollpunkte auf die ersten drei:
P<sub>m−2</sub> = P₀, P<sub>m−1</sub> = P₁, P<sub>m</sub> = P₂. Das ist das Beispiel des Skripts mit m = 6: sieben
Punkte P₀…P₆, von denen P₄, P₅, P₆ auf P₀, P₁, P₂ liegen, sodass die vier Segmente Q₃…Q₆ eine Schleife bilden.</p>
<p>Das Kästchen <strong>Geschlossene Kurve</strong> leistet dasselbe ohne die Kopien: Die Punktindizes laufen
ringsum (mod n), n Punkte ergeben also n Segmente. Die Schaltfläche unten zeigt es an den vier verschiedenen
Punkten: dieselbe Schleife, jetzt als vier Segmente Q₃…Q₆ einer geschlossenen Kurve.</p>`,
  },
  interpolation: {
    title: "Interpolation erzwingen",
    source: "86fd48cb",
    html: `<p>Eine B-Spline-Kurve approximiert ihre Kontrollpunkte; sie geht normalerweise nicht durch sie hindurch.
Wiederholt man einen Punkt dreimal, geht die Kurve durch ihn: hier P₃ = P₄ = P₅. Im Knoten, wo Q₅ auf Q₆ trifft,
fallen die Gewichte (1, 4, 1)/6 alle auf diesen einen Punkt, also erreicht ihn die Kurve; die beiden Segmente
daneben werden zu Strecken, und die Tangente verschwindet dort, sodass die Kurve eine Ecke machen kann.</p>
<p>Wählen Sie einen beliebigen Punkt aus und drücken Sie <strong>Punkt verdreifachen</strong>, um es auszuprobieren
(ein Schritt, der sich rückgängig machen lässt); <strong>Enden klemmen</strong> verdreifacht den ersten und den
letzten Punkt, sodass die Kurve in P₀ beginnt und in P<sub>m</sub> endet.</p>`,
  },
  properties: {
    title: "Eigenschaften uniformer B-Splines",
    source: "a6f7ebe8",
    html: `<ol class="properties">
<li><strong>Lokale Kontrolle</strong>: Jedes Segment hängt von nur vier Punkten ab (wählen Sie einen Punkt aus, um zu
sehen, welche Segmente er bewegt).</li>
<li><strong>Approximiert, interpoliert nicht</strong> die Kontrollpunkte, außer verdreifachten.</li>
<li><strong>Konvexe Hülle</strong>: Jedes Segment liegt in der konvexen Hülle seiner vier Punkte (gezeigt für das
ausgewählte Segment).</li>
<li><strong>Affine Invarianz</strong>: Die Punkte transformieren heißt die Kurve transformieren; probieren Sie den
Bereich „Affine Invarianz“, dort bleibt die größte Abweichung auf Rundungsniveau.</li>
<li><strong>Sehr glatt</strong>: überall C²; der Krümmungskamm (eingeschaltet) ändert sich an den Knoten ohne
Sprünge. Seine Zähne stehen auf der Außenseite jedes Bogens, vom Krümmungsmittelpunkt abgewandt (die Konvention im
CAD), und sind dort länger, wo sich die Kurve stärker biegt.</li>
<li><strong>Mehr Rechenaufwand</strong> als die „gleichwertige“ Bézier-Kurve: Jedes Segment braucht sein eigenes
Matrixprodukt, und jeder Punkt wird von vier Segmenten verwendet.</li>
</ol>`,
  },
  bezier: {
    title: "Bézier- und B-Spline-Kurven im Vergleich",
    source: "82192c69",
    html: `<p>Eine einzige Bézier-Kurve desselben Polygons (gestrichelt) ist ein Polynom vom Grad n − 1: Sie interpoliert
die Endpunkte, aber jeder Punkt bewegt die ganze Kurve, und der Grad wächst mit der Zahl der Punkte. Der B-Spline
bleibt kubisch und lokal.</p>
<p>Jedes B-Spline-Segment <em>ist</em> eine kubische Bézier-Kurve: Seine Bézier-Kontrollpunkte sind zu sehen
(Verbindungspunkte in den Knoten, innere auf den Dritteln der Polygonkanten). Ziehen Sie einen Punkt und vergleichen
Sie, wie viel sich von jeder Kurve bewegt.</p>`,
  },
  "exact-circle": {
    title: "Jenseits des Skripts: ein exakter Kreis",
    // #9 writes this lesson from the string tables: its German is there.
    html: ["circle1", "circle2", "circle3"]
      .map((k) => `<p>${demoDeAdvanced[`advanced.lesson.${k}` as keyof typeof demoDeAdvanced]}</p>`)
      .join("\n"),
  },
};
