// Entry point of results.html, the teacher's view of an LRS: the language (?lang,
// the lab's saved choice, the browser's), the language switcher, and the results page. Part of
// the same static build as the lab (vite.config.ts: a second input); runs under the strict CSP
// (the school's connect-src must name its LRS: docs/lms.md).

import './results.css';
import { createI18n, pickLanguage } from '../../i18n/index';
import { mountLanguageSwitcher } from '../../ui/index';
import { mountResultsPage } from './results-page';

function savedLanguage(): string | null {
  try {
    return localStorage.getItem('meniscus.lang');
  } catch {
    return null;
  }
}

const lang = new URLSearchParams(location.search.slice(0, 256)).get('lang');
const i18n = createI18n(pickLanguage(lang, savedLanguage(), navigator.language));
document.documentElement.lang = i18n.language;
i18n.onChange((l) => {
  document.documentElement.lang = l;
});
const root = document.getElementById('results')!;
const bar = document.createElement('div');
bar.className = 'results-lang';
root.appendChild(bar);
mountLanguageSwitcher(bar, { i18n });
mountResultsPage(root, i18n, (url, init) => fetch(url, { ...init, credentials: 'omit', cache: 'no-store' }));
