#include "analyzers/html_report/page_style.h"

namespace skillscope::analyzers::html {

const char* const kPageStyle = R"css(
:root {
  color-scheme: light dark;
  --bg: #ffffff; --fg: #1d2127; --muted: #5b6470; --rule: #d5d9df; --card: #f5f7f9;
  --turf: #e4f1e4; --line: #7d8c7d; --yellow: #d4a300; --blue: #2a62c9; --nobody: #c9ced6;
  --completed: #1f9d55; --intercepted: #d64545; --out: #8a8f98; --goal: #b8860b;
  --missed: #e07b1a; --other: #8e5bd0; --heat: #e0452b; --steal: #111111;
}
@media (prefers-color-scheme: dark) {
  :root {
    --bg: #15181d; --fg: #e3e6ea; --muted: #9aa3ad; --rule: #343a43; --card: #1e232a;
    --turf: #1f2e22; --line: #6f8a73; --yellow: #e8c040; --blue: #6d9bf0; --nobody: #454c57;
    --completed: #46c47d; --intercepted: #f06a6a; --out: #9aa0aa; --goal: #e2b43c;
    --missed: #f59a45; --other: #b48cf0; --heat: #ff6a4d; --steal: #f2f2f2;
  }
}
* { box-sizing: border-box; }
body { margin: 0 auto; max-width: 1180px; padding: 24px 32px 48px; background: var(--bg);
  color: var(--fg); font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; }
h1 { font-size: 26px; margin: 0 0 4px; }
h2 { font-size: 20px; margin: 32px 0 10px; padding-bottom: 4px; border-bottom: 1px solid var(--rule); }
h3 { font-size: 16px; margin: 18px 0 8px; }
a { color: var(--blue); }
code { font: 12.5px/1.3 ui-monospace, "DejaVu Sans Mono", monospace; }
.muted { color: var(--muted); }
.score { font-size: 34px; font-weight: 700; margin: 8px 0; }
.score .yellow { color: var(--yellow); } .score .blue { color: var(--blue); }
dl.facts { display: grid; grid-template-columns: max-content 1fr; gap: 2px 16px; margin: 8px 0; }
dl.facts dt { color: var(--muted); } dl.facts dd { margin: 0; overflow-wrap: anywhere; }
.teams { display: grid; grid-template-columns: repeat(auto-fit, minmax(340px, 1fr)); gap: 20px; }
.card table { width: 100%; }
.card { overflow-x: auto; background: var(--card); border: 1px solid var(--rule); border-radius: 8px; padding: 12px 16px; }
table { border-collapse: collapse; margin: 6px 0 10px; font-size: 14px; }
caption { text-align: left; font-weight: 600; padding: 4px 0; }
th, td { border-bottom: 1px solid var(--rule); padding: 3px 7px; text-align: left; vertical-align: top; }
th { color: var(--muted); font-weight: 600; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.list { max-height: 520px; overflow: auto; border: 1px solid var(--rule); border-radius: 6px; }
.list table { margin: 0; width: 100%; }
.list td, .list th { white-space: nowrap; }
.list th { position: sticky; top: 0; background: var(--card); }
figure { margin: 12px 0 20px; break-inside: avoid; }
figcaption { color: var(--muted); font-size: 13px; margin-top: 4px; }
.figs { display: grid; grid-template-columns: repeat(auto-fit, minmax(460px, 1fr)); gap: 16px; }
svg.plot { width: 100%; height: auto; display: block; }
svg text { fill: var(--muted); font-size: 12px; }
svg .turf { fill: var(--turf); }
svg .lines * { fill: none; stroke: var(--line); stroke-width: 2; }
svg .lines .goal { stroke-width: 6; }
svg .axis line, svg .grid { stroke: var(--rule); }
svg .span.yellow, svg .bar.yellow.success { fill: var(--yellow); }
svg .span.blue, svg .bar.blue.success { fill: var(--blue); }
svg .span.nobody { fill: var(--nobody); }
svg .bar.total { fill: none; stroke-width: 2; }
svg .bar.total.yellow { stroke: var(--yellow); } svg .bar.total.blue { stroke: var(--blue); }
svg line.pass { stroke-width: 3; }
svg line.pass.threat { stroke-dasharray: 8 5; }
svg .threat-mark { fill: none; stroke: var(--heat); stroke-width: 2; }
svg .heat { fill: var(--heat); }
svg .steal { stroke: var(--steal); stroke-width: 3; }
.completed { stroke: var(--completed); fill: var(--completed); }
.intercepted { stroke: var(--intercepted); fill: var(--intercepted); }
.out { stroke: var(--out); fill: var(--out); }
.goal { stroke: var(--goal); fill: var(--goal); }
.missed { stroke: var(--missed); fill: var(--missed); }
.other { stroke: var(--other); fill: var(--other); }
.legend { display: flex; flex-wrap: wrap; gap: 6px 14px; font-size: 13px; color: var(--muted); }
.legend .swatch { display: inline-block; width: 18px; height: 4px; vertical-align: middle; margin-right: 5px; }
.legend .swatch.completed { background: var(--completed); } .legend .swatch.intercepted { background: var(--intercepted); }
.legend .swatch.out { background: var(--out); } .legend .swatch.goal { background: var(--goal); }
.legend .swatch.missed { background: var(--missed); } .legend .swatch.other { background: var(--other); }
.legend .swatch.yellow { background: var(--yellow); height: 10px; }
.legend .swatch.blue { background: var(--blue); height: 10px; }
.legend .swatch.nobody { background: var(--nobody); height: 10px; }
.wide { overflow-x: auto; }
footer { margin-top: 40px; color: var(--muted); font-size: 13px; }
@media print {
  :root { --bg: #fff; --fg: #000; --card: #fff; --muted: #444; }
  body { max-width: none; padding: 0; font-size: 11pt; }
  .list { max-height: none; overflow: visible; border: 0; }
  .list th { position: static; }
  h2 { break-after: avoid; }
  section, figure, table { break-inside: avoid-page; }
  a { color: inherit; text-decoration: none; }
}
)css";

}  // namespace skillscope::analyzers::html
