// Axis-aligned boxes, for the labels that must not overlap (the layout's choice and the tests).
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

export function intersect(a: Box, b: Box): boolean {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

// Whether any two of the boxes overlap (a sweep over x: boxes sorted by their left edge).
export function overlaps(boxes: Box[]): boolean {
  const sorted = [...boxes].sort((a, b) => a.x - b.x);
  for (let i = 0; i < sorted.length; ++i)
    for (let j = i + 1; j < sorted.length && sorted[j].x < sorted[i].x + sorted[i].width; ++j)
      if (intersect(sorted[i], sorted[j])) return true;
  return false;
}
