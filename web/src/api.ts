// The monitor API's shapes (docs/monitor.md) and its calls.

export interface NetNode {
  id: string;
  name: string;
  position?: [number, number];
  activity?: string; // a place's activity (docs/supervisor.md)
  color?: string; // a place's colour on the trajectory SVG ("#rrggbb")
  guard?: string; // a transition's guard, as the mission file writes it
}
export interface Net {
  name: string;
  places: NetNode[];
  transitions: NetNode[];
  arcs: { from: string; to: string; weight: number }[];
  initial_marking: Record<string, number>;
}
export interface World {
  name: string;
  width: number;
  height: number;
  obstacles: [number, number][][];
  target: { x: number; y: number; radius: number; color: string };
  start: { x: number; y: number; heading: number };
}
export interface Frame {
  pan_deg: number;
  ir_adc: number[];
}
export interface CycleState {
  cycle: number;
  time_s?: number;
  place: string;
  true_pose?: [number, number, number];
  believed_pose?: [number, number, number];
  senses?: Frame[];
  variables?: Record<string, number>;
  marking?: Record<string, number>;
  fired?: string | null;
  fis?: { inputs: number[]; activation: number[]; action: string; walk_cm: number; rules?: number[] };
  link?: Record<string, number>;
  commands?: { motion: string; bumped?: boolean; fell?: boolean; angle_deg?: number }[];
}
export interface State {
  sequence: number;
  state: CycleState;
  summary: { outcome: string; fired: string[] };
  running: boolean;
  speed: number;
  world: string;
  map?: RobotMap | null;
}
// The robot's own map (docs/monitor.md): one character a cell, rows from the lowest.
export interface RobotMap {
  cell_m: number;
  frame: [number, number, number];
  corner: [number, number];
  columns: number;
  rows: number;
  cells: string;
  goals?: [number, number][]; // exploration goals, as (column, row) of the cells above
  plan?: [number, number][]; // the path to the pursued goal, in the map's frame (goal first)
}

// The mission's FIS (GET /api/fis).
export interface FisVariable {
  name: string;
  description: string;
  range?: [number, number];
  terms: { name: string; membership?: number[] }[];
  categorical?: boolean;
}
export interface FisSurface {
  x: string;
  y: string;
  output: string;
  columns: number;
  rows: number;
  x_range: [number, number];
  y_range: [number, number];
  values: (number | null)[];
  held?: Record<string, number>;
}
export interface Fis {
  name: string;
  description: string;
  inputs: FisVariable[];
  outputs: FisVariable[];
  rules: string[];
  surfaces: FisSurface[];
}

async function json<T>(response: Response): Promise<T> {
  const body = await response.json();
  if (!response.ok) throw new Error(body.error ?? `HTTP ${response.status}`);
  return body as T;
}

// A server started with --token wants it on every API request: `?token=SECRET` in the page's
// address is sent as a bearer token (and, for the event stream, which cannot send headers, in
// its address).
export const token = new URLSearchParams(location.search).get("token") ?? undefined;
const auth = (): Record<string, string> => (token ? { Authorization: `Bearer ${token}` } : {});
const read = (path: string) => fetch(path, { headers: auth() });

export const getNet = () => read("/api/net").then((r) => json<Net>(r));
export const getWorld = (name?: string) =>
  read(name ? `/api/world?name=${encodeURIComponent(name)}` : "/api/world").then((r) =>
    json<World>(r),
  );
export const getFis = () => read("/api/fis").then((r) => json<Fis>(r));
export const getState = () => read("/api/state").then((r) => json<State>(r));
export const eventsUrl = () =>
  token ? `/api/events?token=${encodeURIComponent(token)}` : "/api/events";

export function control(body: Record<string, unknown>) {
  const headers: Record<string, string> = { "Content-Type": "application/json", ...auth() };
  return fetch("/api/control", { method: "POST", headers, body: JSON.stringify(body) }).then((r) =>
    json<{ ok: boolean; running: boolean }>(r),
  );
}
