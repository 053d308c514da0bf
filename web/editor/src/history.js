// Undo and redo: the editor's state as a list of versions. `commit` records a
// change (undoable); `replace` updates the present without a record (the server's
// computed ports, a save's new keys); `reset` starts afresh (another file opened).
import { useCallback, useState } from 'react';

const LIMIT = 200;

export function useHistory() {
  const [h, setH] = useState({ past: [], present: null, future: [] });
  const commit = useCallback((change) => setH((old) => {
    const next = change(old.present);
    if (next === old.present) return old;
    return { past: [...old.past.slice(-LIMIT + 1), old.present], present: next, future: [] };
  }), []);
  const replace = useCallback((change) => setH((old) => ({ ...old, present: change(old.present) })), []);
  const reset = useCallback((present) => setH({ past: [], present, future: [] }), []);
  const undo = useCallback(() => setH((old) => (old.past.length === 0 ? old : {
    past: old.past.slice(0, -1), present: old.past[old.past.length - 1], future: [old.present, ...old.future],
  })), []);
  const redo = useCallback(() => setH((old) => (old.future.length === 0 ? old : {
    past: [...old.past, old.present], present: old.future[0], future: old.future.slice(1),
  })), []);
  return { state: h.present, commit, replace, reset, undo, redo, canUndo: h.past.length > 0, canRedo: h.future.length > 0 };
}
