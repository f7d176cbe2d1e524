// Marks at the edges of a frame's work on the browser's performance trace (console.timeStamp:
// a trace event with the wall clock and the thread's own CPU clock), on the page's thread and on
// the model's worker. The browser bench (scripts/bench-browser.mjs, ?marks) reads each thread's
// CPU time per frame between them: what the thread itself did, without the time this machine's
// CPU rasterizer held the cores. Off, they cost one branch.

let on = false;

export function traceMarks(enabled: boolean): void {
  on = enabled;
}

export function traceMark(name: string): void {
  if (on) console.timeStamp(name);
}
