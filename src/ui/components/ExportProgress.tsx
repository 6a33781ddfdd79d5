/** How far an export is: a progress bar while it runs, and what went wrong when it failed. */
export function ExportProgress({ progress, error }: { progress: { done: number; total: number } | null; error: string | null }) {
  return (
    <>
      {progress && (
        <progress aria-label="Export progress" max={progress.total} value={progress.done}>
          {progress.done} / {progress.total}
        </progress>
      )}
      {error && <p role="alert">{error}</p>}
    </>
  );
}
