// The live monitor's dashboard: the net, the arena, the sensors, the FIS's reasoning and the
// events of the mission `pfnav serve` runs, streamed cycle by cycle (docs/monitor.md).
import "./style.css";
import {
  control,
  eventsUrl,
  getNet,
  getState,
  getWorld,
  type CycleState,
  type Net,
  type State,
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
  const [net, world, first] = await Promise.all([getNet(), getWorld(), getState()]);
  const netView = new NetView($<HTMLElement>("net") as unknown as SVGSVGElement, net);
  let arena = new ArenaView($<HTMLElement>("arena") as unknown as SVGSVGElement, world);
  const series = new SeriesView($<HTMLCanvasElement>("series"));
  const fis = new FisView($("fis"));
  const events = $<HTMLOListElement>("events");
  const select = $<HTMLSelectElement>("transition");
  for (const t of net.transitions) select.add(new Option(`${t.id} — ${t.name}`, t.id));
  let lastSequence = 0;
  const moves = tokenMoves(net);

  const show = (s: CycleState, running?: boolean) => {
    netView.update(s.marking ?? net.initial_marking, s.fired);
    arena.update(s);
    series.push(s.variables);
    fis.update(s);
    showLink(s.link);
    // The header names what the net shows: the places marked after this cycle's firing (the
    // log's `place` is where the cycle ran, before it).
    $("place").textContent = s.marking ? markedPlaces(s.marking) : s.place ?? "–";
    $("cycle").textContent = String(s.cycle);
    $("time").textContent = (s.time_s ?? 0).toFixed(1);
    if (s.fired) {
      const li = document.createElement("li");
      li.textContent = `cycle ${s.cycle}: ${s.fired}: ${moves.get(s.fired) ?? "?"}`;
      events.prepend(li);
      while (events.children.length > 200) events.lastChild?.remove();
    }
    if (running !== undefined) setRunning(running);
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
    show(JSON.parse(e.data) as CycleState);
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
    arenaSvg.replaceChildren();
    arena = new ArenaView(arenaSvg, await getWorld(worldName));
    series.clear();
    events.replaceChildren();
  };
  const drawUpTo = async (k: number) => {
    if (!replaying) return;
    await fresh(replayWorld);
    for (let i = 0; i <= k && i < replaying.length; ++i) show(replaying[i]);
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
    const w = await getWorld();
    const svg = $<HTMLElement>("arena") as unknown as SVGSVGElement;
    svg.replaceChildren();
    arena = new ArenaView(svg, w);
    series.clear();
    events.replaceChildren();
    showState(await getState());
  };
}

main().catch((err) => {
  $("error").textContent = `cannot reach the monitor: ${(err as Error).message}`;
});
