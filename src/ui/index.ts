// Framework-free DOM panels the app mounts. Each `mountX(parent, opts)` returns
// `{ root, update(), destroy() }` and follows its model by subscription.
export type { Mounted } from './dom';
export { drawCurve, equivalencePoint, type PlotGeometry, plotGeometry } from './curve-plot';
export { type LessonPanelOptions, mountLessonPanel } from './lesson-panel';
export { mountLanguageSwitcher } from './language-switcher';
export { mountNotebookPanel, type NotebookPanelOptions } from './notebook-panel';
