// Just enough of OGC WKT (1 and 2) to find what a coordinate system is: its name, its own
// EPSG code (the AUTHORITY/ID directly inside it, not those of its datum or units) and, for
// a compound system, its horizontal and vertical parts. proj4 itself parses the full text.

export interface WktNode {
  keyword: string;
  args: (string | number | WktNode)[];
  /** The node's text span in the source, for handing one part to proj4. */
  start: number;
  end: number;
}

/** Parses `KEYWORD[arg, "text", NESTED[...]]`; throws on unbalanced brackets. */
export function parseWkt(src: string): WktNode {
  let i = 0;
  const skip = () => { while (i < src.length && /[\s,]/.test(src[i])) i++; };
  function node(): WktNode {
    skip();
    const start = i;
    while (i < src.length && /[A-Za-z0-9_]/.test(src[i])) i++;
    const keyword = src.slice(start, i).toUpperCase();
    skip();
    if (!keyword || (src[i] !== '[' && src[i] !== '(')) throw new Error(`WKT: expected KEYWORD[ at character ${start}`);
    const close = src[i] === '[' ? ']' : ')';
    i++;
    const args: WktNode['args'] = [];
    for (;;) {
      skip();
      if (i >= src.length) throw new Error('WKT: the text ends inside a bracket');
      const c = src[i];
      if (c === close) { i++; break; }
      if (c === '"') {
        let s = '';
        for (i++; i < src.length; i++) {
          if (src[i] === '"') { if (src[i + 1] === '"') { s += '"'; i++; continue; } break; }
          s += src[i];
        }
        i++;
        args.push(s);
      } else if (/[-+.\d]/.test(c)) {
        const m = /^[-+]?[\d.]+(?:[eE][-+]?\d+)?/.exec(src.slice(i, i + 40));
        if (!m) throw new Error(`WKT: bad number at character ${i}`);
        args.push(Number(m[0]));
        i += m[0].length;
      } else {
        const save = i;
        while (i < src.length && /[A-Za-z0-9_]/.test(src[i])) i++;
        skip();
        if (src[i] === '[' || src[i] === '(') { i = save; args.push(node()); }
        else args.push(src.slice(save, i).trim()); // a bare enum such as EAST
      }
    }
    return { keyword, args, start, end: i };
  }
  return node();
}

const children = (n: WktNode): WktNode[] => n.args.filter((a): a is WktNode => typeof a === 'object');

/** The EPSG code in the node's own AUTHORITY["EPSG","3067"] or ID["EPSG",3067]. */
export function wktEpsg(n: WktNode): number | undefined {
  for (const c of children(n)) {
    if ((c.keyword === 'AUTHORITY' || c.keyword === 'ID') && String(c.args[0]).toUpperCase() === 'EPSG') {
      const code = Number(c.args[1]);
      if (Number.isInteger(code)) return code;
    }
  }
  return undefined;
}

export const wktName = (n: WktNode): string => (typeof n.args[0] === 'string' ? n.args[0] : n.keyword);

const HORIZONTAL = /^(PROJCS|GEOGCS|GEOCCS|PROJCRS|GEOGCRS|GEODCRS|PROJECTEDCRS|GEOGRAPHICCRS|GEODETICCRS|BASEGEOGCRS)$/;
const VERTICAL = /^(VERT_CS|VERTCS|VERTCRS|VERTICALCRS)$/;

/** The horizontal and vertical parts of a (possibly compound) coordinate system. */
export function wktParts(root: WktNode): { horizontal?: WktNode; vertical?: WktNode } {
  if (HORIZONTAL.test(root.keyword)) return { horizontal: root };
  if (VERTICAL.test(root.keyword)) return { vertical: root };
  const kids = children(root);
  return { horizontal: kids.find((c) => HORIZONTAL.test(c.keyword)), vertical: kids.find((c) => VERTICAL.test(c.keyword)) };
}
