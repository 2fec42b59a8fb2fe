// The live monitor's dashboard: the net, the arena, the sensors, the FIS's reasoning and the
// events of the mission `pfnav serve` runs, streamed cycle by cycle (docs/monitor.md).
import "./style.css";
import {
  control,
  eventsUrl,
  getFis,
  getNet,
  getState,
  getWorld,
  type CycleState,
  type Net,
  type NetNode,
  type State,
  type World,
} from "./api";
import { ArenaView } from "./arena_view";
import { FisView } from "./fis_view";
import { NetView } from "./net_view";
import { SeriesView } from "./series_view";

const $ = <T extends HTMLElement>(id: string) => document.getElementById(id) as T;

// What each transition does to the tokens, e.g. "P2 → P9": the places it consumes from and
// produces into (a place it only reads, an arc both ways, is left out of both sides).
function tokenMoves(net: Net): Map<string, string> {
  const transitions = new Set(net.transitions.map((t) => t.id));
  const inputs = new Map<string, string[]>(), outputs = new Map<string, string[]>();
  const add = (m: Map<string, string[]>, key: string, place: string) => m.set(key, [...(m.get(key) ?? []), place]);
  for (const a of net.arcs) {
    if (transitions.has(a.to)) add(inputs, a.to, a.from);
    else if (transitions.has(a.from)) add(outputs, a.from, a.to);
  }
  const moves = new Map<string, string>();
  for (const t of transitions) {
    const ins = inputs.get(t) ?? [], outs = outputs.get(t) ?? [];
    const from = ins.filter((p) => !outs.includes(p)), to = outs.filter((p) => !ins.includes(p));
    moves.set(t, `${from.join(" + ") || "–"} → ${to.join(" + ") || "–"}`);
  }
  return moves;
}

function markedPlaces(marking: Record<string, number>): string {
  const marked = Object.entries(marking).filter(([, n]) => n > 0);
  return marked.map(([p, n]) => (n > 1 ? `${n}×${p}` : p)).join(" + ") || "–";
}

// Reset restarts the world being served unless the user picks another: the menu shows it (a
// world given to `pfnav serve --world FILE` joins the menu by its name).
function keepWorldSelected(world: string) {
  const menu = $<HTMLSelectElement>("reset-world");
  if (![...menu.options].some((o) => o.value === world)) menu.add(new Option(world, world));
  menu.value = world;
}

async function main() {
  const [net, world, first, fisModel] = await Promise.all([getNet(), getWorld(), getState(), getFis()]);
  const netView = new NetView($<HTMLElement>("net") as unknown as SVGSVGElement, net);
  const placeColours = new Map(net.places.filter((p) => p.color).map((p) => [p.id, p.color!]));
  const newArena = (svg: SVGSVGElement, w: World) => new ArenaView(svg, w, showPathLegend, placeColours);
  let arena = newArena($<HTMLElement>("arena") as unknown as SVGSVGElement, world);
  const series = new SeriesView($("series"));
  const fis = new FisView($("fis"), fisModel);
  const events = $<HTMLOListElement>("events");
  const select = $<HTMLSelectElement>("transition");
  for (const t of net.transitions) select.add(new Option(`${t.id} — ${t.name}`, t.id));
  let lastSequence = 0;
  const moves = tokenMoves(net);

  let latest: CycleState | undefined;
  let selected: string | undefined; // the transition whose guard is shown
  const showDetail = () => {
    const t = net.transitions.find((n) => n.id === selected);
    if (!t || !latest) return;
    $("net-detail").replaceChildren(...transitionDetail(t, latest, netView.enabled().includes(t.id)));
  };
  $("net").addEventListener("click", (e) => {
    const g = (e.target as Element).closest(".transition") as SVGGElement | null;
    if (!g?.dataset.id) return;
    selected = g.dataset.id;
    showDetail();
  });
  let linkLosses = 0;
  let wasFallen = false;
  const event = (text: string, kind: string) => {
    const li = document.createElement("li");
    li.textContent = text;
    li.className = kind;
    events.prepend(li);
    while (events.children.length > 200) events.lastChild?.remove();
  };
  // A cycle's lasting marks: the path, the collisions and falls, the events, the chart's row.
  // `replayed`: one of a log's cycles drawn again up to the scrubbed one — the caller gives the
  // chart the whole log at once (redrawing per cycle made scrubbing a long log quadratic).
  const record = (s: CycleState, replayed = false) => {
    arena.update(s);
    if (!replayed) series.append(s);
    if (s.fired) event(`cycle ${s.cycle}: ${s.fired}: ${moves.get(s.fired) ?? "?"}`, "fired");
    for (const c of s.commands ?? []) {
      if (c.bumped) event(`cycle ${s.cycle}: collision (${c.motion.replaceAll("_", " ")})`, "collision");
      if (c.fell) event(`cycle ${s.cycle}: fall (${c.motion.replaceAll("_", " ")})`, "fall");
    }
    const fallen = (s.variables?.fallen ?? 0) > 0;
    if (fallen && !wasFallen && !(s.commands ?? []).some((c) => c.fell)) event(`cycle ${s.cycle}: fall`, "fall");
    wasFallen = fallen;
    const losses = s.link?.link_losses ?? 0;
    if (losses > linkLosses) event(`cycle ${s.cycle}: link lost (${losses} in all)`, "link");
    linkLosses = losses;
  };
  // The panels that show one cycle: the net (with the last transition fired up to it), the FIS,
  // the link, the header. Drawn once per batch of cycles, not per cycle.
  const render = (s: CycleState, fired: string | null | undefined, running?: boolean, replayed = false) => {
    latest = s;
    netView.update(s.marking ?? net.initial_marking, fired);
    if (!replayed) {
      series.draw();
      showDetail();
      fis.update(s);
    }
    showLink(s.link);
    // The header names what the net shows: the places marked after this cycle's firing (the
    // log's `place` is where the cycle ran, before it).
    $("place").textContent = s.marking ? markedPlaces(s.marking) : s.place ?? "–";
    $("cycle").textContent = String(s.cycle);
    $("time").textContent = (s.time_s ?? 0).toFixed(1);
    if (running !== undefined) setRunning(running);
  };
  const show = (s: CycleState, running?: boolean) => {
    record(s);
    render(s, s.fired, running);
  };
  // Cycles come faster than a screen can show them (a fast run sends thousands a second): those
  // of one frame are recorded, then the panels drawn once. A hidden page has no frames; it
  // catches up four times a second so that the queue stays short.
  let pending: CycleState[] = [];
  const drawPending = () => {
    const batch = pending;
    pending = [];
    if (replaying || batch.length === 0) return;
    let fired: string | null | undefined;
    for (const s of batch) {
      record(s);
      fired = s.fired ?? fired;
    }
    render(batch[batch.length - 1], fired);
  };
  const queue = (s: CycleState) => {
    pending.push(s);
    if (pending.length > 1) return;
    if (document.hidden) setTimeout(drawPending, 250);
    else requestAnimationFrame(drawPending);
  };
  // Over a link: its statistics (docs/protocol.md), the most telling first.
  const showLink = (link?: Record<string, number>) => {
    const panel = $("link-panel");
    panel.hidden = !link;
    if (!link) return;
    const keys = ["loss", "link_losses", "retransmissions", "rtt_mean_ms", "commands", "crc_errors", "given_up"];
    $("link").replaceChildren(
      ...keys.filter((k) => k in link).flatMap((k) => {
        const dt = document.createElement("dt");
        dt.textContent = k.replaceAll("_", " ");
        const dd = document.createElement("dd");
        dd.dataset.key = k;
        dd.textContent = k === "loss" ? `${(100 * link[k]).toFixed(1)} %` : link[k].toFixed(k.endsWith("ms") ? 2 : 0);
        return [dt, dd];
      }),
    );
  };
  const setRunning = (running: boolean) => {
    const status = $("status");
    status.dataset.running = String(running);
    status.textContent = running ? "running" : "paused";
  };
  const showState = (st: State) => {
    lastSequence = st.sequence;
    $("world").textContent = st.world;
    keepWorldSelected(st.world);
    $<HTMLInputElement>("speed").value = String(st.speed);
    show(st.state, st.running);
  };
  showState(first);

  let replaying: CycleState[] | null = null;  // a loaded run log: live events are not shown
  const stream = new EventSource(eventsUrl());
  stream.onmessage = (e) => {
    const id = Number(e.lastEventId);
    if (replaying || id <= lastSequence) return;
    lastSequence = id;
    queue(JSON.parse(e.data) as CycleState);
  };

  const act = async (body: Record<string, unknown>) => {
    $("error").textContent = "";
    try {
      const r = await control(body);
      setRunning(r.running);
      if (body.command !== "start") showState(await getState());
    } catch (err) {
      $("error").textContent = String((err as Error).message);
    }
  };
  $("start").onclick = () => act({ command: "start" });
  $("pause").onclick = () => act({ command: "pause" });
  $("step").onclick = () => act({ command: "step" });
  $("fire").onclick = () => act({ command: "fire", transition: select.value });
  $("fall").onclick = () => act({ command: "fault", fault: "fall" });
  $("speed").onchange = () => act({ command: "speed", speed: Number($<HTMLInputElement>("speed").value) });
  // Replay: a run log's cycles, drawn up to the scrubbed one (the views are rebuilt from the
  // start, so that the path and the series are those of the cycles before it).
  const arenaSvg = $<HTMLElement>("arena") as unknown as SVGSVGElement;
  const scrub = $<HTMLInputElement>("scrub");
  const fresh = async (worldName?: string) => {
    pending = []; // cycles of the run before, not yet drawn
    arenaSvg.replaceChildren();
    arena = newArena(arenaSvg, await getWorld(worldName));
    series.clear();
    events.replaceChildren();
    linkLosses = 0;
    wasFallen = false;
  };
  const drawUpTo = async (k: number) => {
    if (!replaying) return;
    await fresh(replayWorld);
    const last = Math.min(k, replaying.length - 1);
    let fired: string | null | undefined;
    for (let i = 0; i <= last; ++i) {
      record(replaying[i], true);
      fired = replaying[i].fired ?? fired;
    }
    if (last >= 0) {
      render(replaying[last], fired, undefined, true);
      showDetail();
      fis.update(replaying[last]);
    }
    series.setAll(replaying); // the whole run, the scrubbed cycle marked
    series.mark(replaying[k]?.time_s ?? null);
    $("replay-status").textContent = `replaying: cycle ${replaying[k]?.cycle ?? 0} of ${replaying.length}`;
    $("world").textContent = `${replayWorld ?? "?"} (log)`;
  };
  let replayWorld: string | undefined;
  $<HTMLInputElement>("replay-file").onchange = async (e) => {
    const file = (e.target as HTMLInputElement).files?.[0];
    if (!file) return;
    const lines = (await file.text()).split("\n").filter((l) => l.trim());
    try {
      const parsed = lines.map((l) => JSON.parse(l));
      const header = parsed.find((l) => "pfnav_log" in l);
      replayWorld = header?.world;
      replaying = parsed.filter((l) => !("pfnav_log" in l)) as CycleState[];
    } catch (err) {
      $("error").textContent = `not a run log: ${(err as Error).message}`;
      return;
    }
    scrub.max = String(Math.max(0, replaying.length - 1));
    scrub.value = scrub.max;
    scrub.disabled = false;
    $<HTMLButtonElement>("live").disabled = false;
    await drawUpTo(replaying.length - 1);
  };
  scrub.oninput = () => drawUpTo(Number(scrub.value));
  $("live").onclick = async () => {
    replaying = null;
    scrub.disabled = true;
    $<HTMLButtonElement>("live").disabled = true;
    $("replay-status").textContent = "live";
    await fresh();
    showState(await getState());
  };

  $("reset").onclick = async () => {
    await act({ command: "reset", world: $<HTMLSelectElement>("reset-world").value });
    await fresh();
    showState(await getState());
  };

  // The robot's map is in /api/state only (it is large for the event stream): fetched once a
  // second while live.
  setInterval(async () => {
    if (replaying || document.hidden) return;
    try {
      arena.setMap((await getState()).map);
    } catch {
      // the next tick tries again; the stream's own error shows a lost server
    }
  }, 1000);
}

// Which place each path colour stands for, in the order they were first marked.
function showPathLegend(colours: Map<string, string>) {
  const items = [...colours].map(([place, colour]) => {
    const span = document.createElement("span");
    span.className = "path-key";
    span.dataset.place = place;
    span.style.setProperty("--colour", colour);
    span.textContent = place;
    return span;
  });
  $("path-legend").replaceChildren("path by place: ", ...items);
}

// A transition's guard with the current value of each variable in it, and whether the tokens
// enable it (a guard that holds fires only an enabled transition).
function transitionDetail(t: NetNode, s: CycleState, enabled: boolean): Node[] {
  const guard = t.guard || "true";
  const names = [...new Set(guard.match(/[A-Za-z_][A-Za-z_0-9]*/g) ?? [])];
  const values = names
    .filter((n) => s.variables && n in s.variables)
    .map((n) => `${n} = ${Number(s.variables![n].toFixed(3))}`);
  const head = document.createElement("b");
  head.textContent = `${t.id}: ${t.name}`;
  const rest = document.createTextNode(
    ` — guard: ${guard}${values.length ? ` (now ${values.join(", ")})` : ""} — ${
      enabled ? "enabled by the marking" : "not enabled: an input place lacks tokens"
    }`,
  );
  return [head, rest];
}

main().catch((err) => {
  $("error").textContent = `cannot reach the monitor: ${(err as Error).message}`;
});
