// The language switcher: a labelled <select> of 日本語 / English that switches the
// I18n at runtime; `onChange` lets the app also switch the LessonPlayer and save the choice.

import { type I18n, LANGUAGES, type Language } from '../i18n/index';
import { el, type Mounted } from './dom';

export function mountLanguageSwitcher(parent: HTMLElement, opts: { i18n: I18n; onChange?: (lang: Language) => void }): Mounted {
  const { i18n } = opts;
  const root = el('label', 'language-switcher');
  const caption = el('span', 'language-label');
  const select = el('select', 'language-select');
  for (const l of LANGUAGES) {
    const o = el('option');
    o.value = l;
    select.append(o);
  }
  root.append(caption, select);
  parent.appendChild(root);
  select.addEventListener('change', () => {
    const l = select.value as Language;
    void i18n.setLanguage(l).then(() => opts.onChange?.(l));
  });
  const render = () => {
    caption.textContent = i18n.t('lang.label');
    for (const o of Array.from(select.options)) o.textContent = i18n.t(`lang.${o.value}`);
    select.value = i18n.language;
  };
  const off = i18n.onChange(render);
  render();
  return {
    root,
    update: render,
    destroy() {
      off();
      root.remove();
    },
  };
}
