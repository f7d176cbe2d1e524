// ?ea: counts event listeners added and removed through EventTarget (installed before the lab
// is built), so the soak can tell a leak of listeners from a steady state. A listener added
// twice to the same target counts twice: the figure is for trends, not an exact census (the
// soak also reads CDP's Memory.getDOMCounters).

let added = 0;
let removed = 0;
let installed = false;

export function installListenerCount(): void {
  if (installed) return;
  installed = true;
  const proto = EventTarget.prototype;
  const add = proto.addEventListener;
  const remove = proto.removeEventListener;
  proto.addEventListener = function (this: EventTarget, ...args: Parameters<EventTarget['addEventListener']>) {
    added++;
    return add.apply(this, args);
  };
  proto.removeEventListener = function (this: EventTarget, ...args: Parameters<EventTarget['removeEventListener']>) {
    removed++;
    return remove.apply(this, args);
  };
}

export function listenerCount(): { added: number; removed: number; live: number } {
  return { added, removed, live: added - removed };
}
