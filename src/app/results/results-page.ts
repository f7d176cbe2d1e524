// The teacher's results page: the LRS endpoint and credentials are typed into the
// page and kept in its memory only (the form is never submitted — its submit is handled here,
// and it says POST, so not even a failed script would put them in the URL; never stored or
// logged); "Load" reads the statements (src/lms/lrs-query.ts) and shows one row per lesson and
// learner (src/lms/results.ts): status, score, answers against the learner's unknowns, time
// spent; "Export CSV" downloads the table with a UTF-8 BOM. Every failure is a message in the
// page (role=alert). textContent only.

import type { I18n } from '../../i18n/index';
import { basicAuth, fetchStatements, LrsError, lrsEndpoint, type QueryFetch } from '../../lms/lrs-query';
import { answersText, type ResultRow, type ResultStatus, resultsCsv, summarise, unknownsText } from '../../lms/results';
import { button, download, el } from '../../ui/dom';

const STATUS_KEY: Record<ResultStatus, string> = { passed: 'results.status.passed', failed: 'results.status.failed', completed: 'results.status.completed', 'in progress': 'results.status.inProgress' };

export function mountResultsPage(root: HTMLElement, i18n: I18n, fetchFn: QueryFetch): void {
  const t = i18n.t;
  const h1 = el('h1', 'results-title');
  const intro = el('p', 'results-intro');
  const field = (cls: string, type: string, autocomplete: string) => {
    const label = el('label', `results-field ${cls}`);
    const span = el('span', 'results-label');
    const input = el('input', `results-input ${cls}-input`);
    input.type = type;
    input.autocomplete = autocomplete as AutoFill;
    input.spellcheck = false;
    label.append(span, input);
    return { label, span, input };
  };
  const endpoint = field('results-endpoint', 'url', 'url');
  endpoint.input.placeholder = 'https://lrs.example.org/xAPI/';
  const user = field('results-user', 'text', 'username');
  const pass = field('results-password', 'password', 'current-password');
  const load = button('results-load', '', () => undefined);
  load.type = 'submit';
  const message = el('p', 'results-message');
  message.setAttribute('role', 'alert');
  const csv = button('results-csv', '', () => exportCsv());
  csv.disabled = true;
  const table = el('table', 'results-table');
  const privacy = el('p', 'results-privacy');
  const box = el('form', 'results-form');
  box.method = 'post';
  box.addEventListener('submit', (e) => {
    e.preventDefault();
    void run();
  });
  box.append(endpoint.label, user.label, pass.label, load);
  root.append(h1, intro, box, privacy, message, csv, table);

  let rows: ResultRow[] = [];
  let note: { key: string; values?: Record<string, string | number> } | null = null;

  const titleOf = (r: ResultRow) => r.title[i18n.language === 'ja' ? 'ja-JP' : 'en-US'] ?? Object.values(r.title)[0] ?? r.lesson;
  const statusText = (s: ResultStatus) => t(STATUS_KEY[s]);
  const COLS = ['lesson', 'learner', 'status', 'score', 'answers', 'unknowns', 'time', 'sessions', 'last'] as const;

  const renderTable = () => {
    const head = el('tr');
    for (const c of COLS) head.append(el('th', `results-col-${c}`, t(`results.col.${c}`)));
    const thead = el('thead');
    thead.append(head);
    const tbody = el('tbody');
    for (const r of rows) {
      const tr = el('tr', 'results-row');
      tr.dataset.learner = r.learnerId;
      tr.dataset.lesson = r.lesson;
      const cells: Record<(typeof COLS)[number], string> = {
        lesson: titleOf(r),
        learner: r.learner,
        status: statusText(r.status),
        score: r.score === null ? '' : `${Math.round(r.score * 1000) / 10} %`,
        answers: answersText(r),
        unknowns: unknownsText(r),
        time: t('results.seconds', { s: r.time_s }),
        sessions: String(r.sessions),
        last: r.last,
      };
      for (const c of COLS) tr.append(el('td', `results-cell-${c}`, cells[c]));
      tbody.append(tr);
    }
    table.replaceChildren(thead, tbody);
    table.hidden = rows.length === 0;
  };

  const render = () => {
    document.title = t('results.title');
    h1.textContent = t('results.title');
    intro.textContent = t('results.intro');
    endpoint.span.textContent = t('results.endpoint');
    user.span.textContent = t('results.user');
    pass.span.textContent = t('results.password');
    load.textContent = t('results.load');
    csv.textContent = t('results.csv');
    privacy.textContent = t('results.privacy');
    message.textContent = note ? t(note.key, note.values) : '';
    renderTable();
  };

  const say = (key: string | null, values?: Record<string, string | number>) => {
    note = key ? { key, ...(values ? { values } : {}) } : null;
    message.textContent = note ? t(note.key, note.values) : '';
  };

  const run = async () => {
    const url = lrsEndpoint(endpoint.input.value);
    if (!url) {
      say('results.error.endpoint');
      return;
    }
    load.disabled = true;
    say('results.loading');
    try {
      const statements = await fetchStatements(url.toString(), basicAuth(user.input.value, pass.input.value), fetchFn);
      const s = summarise(statements);
      rows = s.rows;
      if (s.bad > 0) say('results.bad', { n: s.bad, rows: rows.length });
      else say(rows.length ? 'results.count' : 'results.empty', { rows: rows.length, n: statements.length });
    } catch (e) {
      rows = [];
      if (e instanceof LrsError) say(`results.error.${e.kind}`, { status: e.status ?? '' });
      else say('results.error.unreachable');
    } finally {
      load.disabled = false;
      csv.disabled = rows.length === 0;
      renderTable();
    }
  };

  const exportCsv = () => {
    const l = (c: string) => t(`results.col.${c}`);
    download('meniscus-results.csv', 'text/csv;charset=utf-8', resultsCsv(rows, { lesson: l('lesson'), learner: l('learner'), learnerId: l('learnerId'), status: l('status'), score: l('score'), time: l('time'), sessions: l('sessions'), answers: l('answers'), unknowns: l('unknowns'), last: l('last'), statusText, titleOf }));
  };

  i18n.onChange(render);
  render();
}
