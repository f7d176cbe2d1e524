// The notebook panel: the latest entries of the lab notebook, CSV and JSON export,
// and the live titration curve of one container. Follows the Notebook by subscription; the
// curve redraws at most once per animation frame. The curve is an image with a text
// alternative (role="img": its range and the equivalence point, marked on the plot too) and a
// data table view beside it.

import type { I18n } from '../i18n/index';
import type { Notebook, NotebookEntry } from '../lesson/notebook';
import { drawCurve, equivalencePoint } from './curve-plot';
import { button, download, el, type Mounted } from './dom';

export interface NotebookPanelOptions {
  notebook: Notebook;
  i18n: I18n;
  /** the container whose titration curve is plotted (default: the one with the most pH readings) */
  curveContainer?: string;
  /** how many entries the list shows (default 50) */
  maxRows?: number;
  /** the exported file's base name (default "meniscus-notebook") */
  fileName?: string;
  /** display names of containers and droppers (default: their ids) */
  nameOf?: (id: string) => string;
  /** the learner's seed (their unknowns), shown so a teacher can check a result */
  learnerId?: string;
}

export function mountNotebookPanel(parent: HTMLElement, opts: NotebookPanelOptions): Mounted {
  const { notebook, i18n } = opts;
  const maxRows = opts.maxRows ?? 50;
  const base = opts.fileName ?? 'meniscus-notebook';
  const nameOf = opts.nameOf ?? ((id: string) => id);
  const root = el('section', 'notebook-panel');
  const title = el('h2', 'notebook-title');
  const learner = el('p', 'notebook-learner');
  const csv = button('notebook-export-csv', '', () => download(`${base}.csv`, 'text/csv', notebook.toCSV()));
  const json = button('notebook-export-json', '', () => download(`${base}.json`, 'application/json', notebook.toJSONText()));
  const curveTitle = el('h3', 'notebook-curve-title');
  const canvas = el('canvas', 'notebook-curve');
  canvas.width = 320;
  canvas.height = 200;
  canvas.setAttribute('role', 'img');
  const tableBox = el('details', 'notebook-table-box');
  const tableSummary = el('summary');
  const table = el('table', 'notebook-table');
  tableBox.append(tableSummary, table);
  const eqText = el('p', 'notebook-equivalence');
  const list = el('ol', 'notebook-entries');
  root.append(title, ...(opts.learnerId ? [learner] : []), csv, json, curveTitle, canvas, eqText, tableBox, list);
  parent.appendChild(root);

  const line = (e: NotebookEntry): string => {
    const v = {
      dropper: nameOf(e.dropper ?? ''),
      container: nameOf(e.container ?? ''),
      volume: e.volume_mL !== undefined ? String(e.volume_mL) : '',
      pH: e.pH !== undefined ? e.pH.toFixed(2) : '',
      detail: e.detail ?? '',
    };
    return `${e.t_s.toFixed(1)} s  ${i18n.t(`notebook.entry.${e.kind}`, v)}`;
  };

  const curveIdOf = () => {
    let id = opts.curveContainer;
    if (!id) {
      const counts = new Map<string, number>();
      for (const e of notebook.entries) if (e.kind === 'pH' && e.container) counts.set(e.container, (counts.get(e.container) ?? 0) + 1);
      id = [...counts.entries()].sort((a, b) => b[1] - a[1])[0]?.[0];
    }
    return id;
  };
  const curveOf = () => {
    const id = curveIdOf();
    return id ? notebook.titrationCurve(id) : [];
  };

  /** The curve in words (the image's text alternative) and as a table of added mL and pH. */
  const describeCurve = (curve: ReturnType<typeof curveOf>) => {
    const t = i18n.t;
    const eq = equivalencePoint(curve);
    const eqWords = eq ? t('notebook.equivalence', { volume: eq.added_mL.toFixed(2), pH: eq.pH.toFixed(1) }) : '';
    const id = curveIdOf();
    const alt =
      curve.length === 0
        ? t('notebook.curveEmpty')
        : t('notebook.curveAlt', { container: nameOf(id ?? ''), n: curve.length, from: curve[0].pH.toFixed(1), to: curve[curve.length - 1].pH.toFixed(1), volume: curve[curve.length - 1].added_mL.toFixed(2) });
    canvas.setAttribute('aria-label', eqWords ? `${alt} ${eqWords}` : alt);
    eqText.textContent = eqWords;
    eqText.hidden = !eqWords;
    tableSummary.textContent = t('notebook.table');
    const caption = el('caption', '', t('notebook.curve'));
    const head = el('tr');
    for (const k of ['notebook.axisVolume', 'notebook.axisPH']) {
      const th = el('th', '', t(k));
      th.scope = 'col';
      head.append(th);
    }
    const rows = curve.map((p) => {
      const tr = el('tr');
      tr.append(el('td', '', p.added_mL.toFixed(2)), el('td', '', p.pH.toFixed(2)));
      return tr;
    });
    if (eq) {
      const tr = el('tr', 'notebook-table-equivalence');
      const th = el('th', '', t('notebook.equivalenceRow', { volume: eq.added_mL.toFixed(2), pH: eq.pH.toFixed(1) }));
      th.scope = 'row';
      th.colSpan = 2;
      tr.append(th);
      const at = curve.findIndex((p) => p.added_mL > eq.added_mL);
      rows.splice(at < 0 ? rows.length : at, 0, tr);
    }
    const body = el('tbody');
    body.append(...rows);
    const thead = el('thead');
    thead.append(head);
    table.replaceChildren(caption, thead, body);
  };

  const drawPlot = () => {
    const ctx = typeof canvas.getContext === 'function' ? canvas.getContext('2d') : null;
    const curve = curveOf();
    if (ctx) drawCurve(ctx, curve, canvas.width, canvas.height, { x: i18n.t('notebook.axisVolume'), y: i18n.t('notebook.axisPH'), equivalence: i18n.t('notebook.equivalenceMark') });
    describeCurve(curve);
  };

  const render = () => {
    title.textContent = i18n.t('notebook.title');
    if (opts.learnerId) learner.textContent = i18n.t('notebook.learner', { id: opts.learnerId });
    csv.textContent = i18n.t('notebook.exportCsv');
    json.textContent = i18n.t('notebook.exportJson');
    curveTitle.textContent = i18n.t('notebook.curve');
    const entries = notebook.entries.slice(-maxRows);
    list.replaceChildren(...(entries.length ? entries.map((e) => el('li', `notebook-${e.kind}`, line(e))) : [el('li', 'notebook-empty', i18n.t('notebook.empty'))]));
    drawPlot();
  };

  let pending = false;
  const raf = typeof requestAnimationFrame === 'function' ? requestAnimationFrame : (f: () => void) => setTimeout(f, 16);
  const onEntry = () => {
    if (pending) return;
    pending = true;
    raf(() => {
      pending = false;
      render();
    });
  };
  const offNb = notebook.subscribe(onEntry);
  const offLang = i18n.onChange(render);
  render();
  return {
    root,
    update: render,
    destroy() {
      offNb();
      offLang();
      root.remove();
    },
  };
}
