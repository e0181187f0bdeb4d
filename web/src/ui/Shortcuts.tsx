export const SHORTCUTS: [string, string][] = [
  ["Space", "play / pause the compiled track"],
  ["← / →", "step 0.1 s back / forward (Shift: 1 s)"],
  ["Home / End", "to the start / end of the track"],
  ["Ctrl+Z", "undo"],
  ["Ctrl+Shift+Z, Ctrl+Y", "redo"],
  ["Ctrl+S", "save (PUT with If-Match)"],
  ["Ctrl+Enter", "compile"],
  ["↑ / ↓ (J / K)", "select the previous / next keyframe"],
  ["Insert, N", "new keyframe after the selected one"],
  ["Delete", "delete the selected keyframe"],
  ["Alt+↑ / Alt+↓", "move the selected keyframe up / down"],
  ["W / E", "gizmo: move / rotate"],
  ["F", "frame the rig in the 3-D view"],
  ["?", "this list"],
  ["Esc", "close a dialog"],
];

export function ShortcutsDialog({ onClose }: { onClose: () => void }) {
  return (
    <div class="dialog-back" onClick={onClose}>
      <div class="dialog" role="dialog" aria-label="Keyboard shortcuts" onClick={(e) => e.stopPropagation()}>
        <h2>Keyboard shortcuts</h2>
        <table>
          <tbody>
            {SHORTCUTS.map(([k, v]) => <tr key={k}><td><kbd>{k}</kbd></td><td>{v}</td></tr>)}
          </tbody>
        </table>
        <p class="muted">Keys act on the editor when the focus is not in a text field (Ctrl combinations always do).</p>
        <button onClick={onClose}>Close</button>
      </div>
    </div>
  );
}
