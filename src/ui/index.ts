// Framework-free DOM panels the app mounts. Each `mountX(parent, opts)` returns
// `{ root, update(), destroy() }` and follows its model by subscription.
export type { Mounted } from './dom';
export { drawCurve, equivalencePoint, type PlotGeometry, plotGeometry } from './curvePlot';
export { type LessonPanelOptions, mountLessonPanel } from './LessonPanel';
export { mountLanguageSwitcher } from './LanguageSwitcher';
export { mountNotebookPanel, type NotebookPanelOptions } from './NotebookPanel';
