// The formulas as MathML: built with DOM calls only (a tiny fake document here, which also
// refuses to append one node twice), with the notes' misprints corrected.
import { afterAll, beforeAll, describe, expect, it } from "vitest";
import {
  blendingFunctionFormulas,
  blendingMisprint,
  continuityConditions,
  differenceFormulas,
  differenceStartFormulas,
  FORMULAS,
  knotCondition,
  matrixEquation,
  matrixEquationWithNumbers,
  solution,
} from "../../../src/demo/maths/formulas.js";
import { MATHML_NS } from "../../../src/demo/maths/mathml.js";

class FakeNode {
  parent: FakeNode | undefined;
  readonly children: FakeNode[] = [];
  readonly attributes = new Map<string, string>();
  readonly classList = { add: (c: string) => this.attributes.set("class", c) };
  #text = "";
  constructor(
    readonly tag: string,
    readonly ns: string,
  ) {}
  append(...nodes: FakeNode[]): void {
    for (const n of nodes) {
      if (n.parent) throw new Error(`<${n.tag}> appended twice`);
      n.parent = this;
      this.children.push(n);
    }
  }
  setAttribute(k: string, v: string): void {
    this.attributes.set(k, v);
  }
  set textContent(t: string) {
    this.#text = t;
  }
  get textContent(): string {
    return this.#text + this.children.map((c) => c.textContent).join("");
  }
  /** Tags, depth first. */
  tags(): string[] {
    return [this.tag, ...this.children.flatMap((c) => c.tags())];
  }
}

const saved = globalThis.document;
beforeAll(() => {
  (globalThis as { document: unknown }).document = {
    createElementNS: (ns: string, tag: string) => new FakeNode(tag, ns),
  };
});
afterAll(() => {
  (globalThis as { document: unknown }).document = saved;
});

const text = (e: Element) => (e as unknown as FakeNode).textContent.replace(/\s+/g, "");
const node = (e: Element) => e as unknown as FakeNode;

describe("formulas", () => {
  it("are <math> elements in the MathML namespace, without bracket boxes of divs", () => {
    for (const [name, make] of Object.entries(FORMULAS)) {
      const m = node(make());
      expect(m.ns, name).toBe(MATHML_NS);
      expect(["math"]).toContain(m.tag);
      expect(
        m.tags().every((t) => !["div", "span"].includes(t)),
        name,
      ).toBe(true);
    }
  });

  it("write B_{i−1} with +3t (the notes print −3t)", () => {
    const all = text(blendingFunctionFormulas());
    expect(all).toContain("−3t3+3t2+3t+16");
    expect(all).toContain("3t3−6t2+46");
    expect(text(blendingMisprint(-1))).toContain("+3t2−3t+1");
    expect(text(blendingMisprint(1))).toContain("+3t2+3t+1");
  });

  it("give the matrix with the last row 1 4 1 0 (the notes print −1 4 1 0)", () => {
    const m = text(matrixEquation());
    expect(m).toContain("−1 3 −3 1".replace(/ /g, ""));
    expect(m).toContain("1410");
    expect(m).not.toContain("−1410");
    expect(text(solution())).toContain("d=Pi−3+4Pi−2+Pi−16");
    expect(text(knotCondition())).toContain("Q(0)=d=Pi−3+4Pi−2+Pi−16");
  });

  it("state the continuity conditions as the notes' equations, with P_{i−1} − P_{i−2} in condition 3", () => {
    const c = text(continuityConditions());
    expect(c).toContain("Q′(0)=Pi−1−Pi−32");
    expect(c).toContain("Q″(0)=(Pi−1−Pi−2)−(Pi−2−Pi−3)");
    expect(c).toContain("2b=Pi−3−2Pi−2+Pi−1");
    expect(c).toContain("6a+2b=Pi−2−2Pi−1+Pi");
  });

  it("derive the forward differences and their start values", () => {
    const d = text(differenceFormulas());
    expect(d).toContain("=3aδt2+(3aδ2+2bδ)t+aδ3+bδ2+cδ");
    expect(d).toContain("=6aδ2t+6aδ3+2bδ2");
    expect(d).toContain("=6aδ3");
    const s = text(differenceStartFormulas());
    expect(s).toContain("f0=d");
    expect(s).toContain("Δf0=aδ3+bδ2+cδ");
    expect(s).toContain("Δ2f0=6aδ3+2bδ2");
    expect(s).toContain("Δ3f=6aδ3");
  });

  it("put the numbers into the matrix equation with a real minus sign", () => {
    const m = matrixEquationWithNumbers("x", [1.5, -2, 0, 4], [10, 20, 30, -40], [0, 1, 2, 3]);
    const t = text(m);
    expect(t).toContain("ax=1.50");
    expect(t).toContain("bx=−2.00");
    expect(t).toContain("P3,x=−40.0");
    expect(node(m).attributes.get("aria-label")).toBe("Matrix equation for x");
  });
});
