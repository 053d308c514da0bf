// One run at a time from the editor: start (stopping the one under way), follow its
// server-sent events into {columns, units, rows, status, text, error}, stop.
import { useRef, useState, useCallback } from 'react';
import { api } from './api.js';

export function useRun() {
  const [run, setRun] = useState(null);
  const current = useRef(null);  // {id, source, rows}

  const stop = useCallback(async () => {
    const c = current.current;
    if (c && c.id !== undefined) await api.stopRun(c.id).catch(() => {});
  }, []);

  const start = useCallback(async (path, edits, metrics) => {
    const previous = current.current;
    if (previous) {
      if (previous.source) previous.source.close();
      if (previous.id !== undefined) await api.stopRun(previous.id).catch(() => {});
    }
    const mine = { rows: [] };
    current.current = mine;
    setRun({ columns: [], units: [], rows: mine.rows, status: 'starting' });
    let id;
    try {
      ({ id } = await api.startRun(path, edits, metrics));
    } catch (e) {
      setRun({ columns: [], units: [], rows: [], status: 'failed', error: e.message });
      return;
    }
    mine.id = id;
    const source = api.runEvents(id);
    mine.source = source;
    let frame = 0;
    const redraw = () => {
      frame = 0;
      if (current.current === mine) setRun((r) => ({ ...r, rows: mine.rows }));
    };
    source.addEventListener('columns', (e) => {
      const { columns, units } = JSON.parse(e.data);
      setRun((r) => ({ ...r, columns, units, status: 'running' }));
    });
    source.addEventListener('rows', (e) => {
      for (const row of JSON.parse(e.data)) mine.rows.push(row);
      if (!frame) frame = requestAnimationFrame(redraw);
    });
    source.addEventListener('end', (e) => {
      source.close();
      const end = JSON.parse(e.data);
      if (current.current !== mine) return;
      current.current = { ...mine, id: undefined };
      const status = end.error ? 'failed' : end.summary.status;
      setRun((r) => ({ ...r, rows: [...mine.rows], status, text: end.text, summary: end.summary,
                       error: end.error && end.error.message }));
    });
    source.onerror = () => {
      if (source.readyState === EventSource.CLOSED && current.current === mine)
        setRun((r) => ({ ...r, status: r.status === 'running' ? 'disconnected' : r.status }));
    };
  }, []);

  return { run, start, stop, running: !!run && (run.status === 'running' || run.status === 'starting') };
}
