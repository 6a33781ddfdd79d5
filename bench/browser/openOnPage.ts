import type { Page } from 'playwright-core';

/**
 * Opens a scene file in the editor on the page's own thread, through a file input (a text of 100 MB does not pass
 * as an argument of page.evaluate), and returns the milliseconds the opening took there. Throws when it is refused.
 */
export async function openOnPage(page: Page, path: string, name: string): Promise<number> {
  await page.evaluate(() => {
    if (document.getElementById('bench-file')) return;
    const input = document.createElement('input');
    input.type = 'file';
    input.id = 'bench-file';
    document.body.append(input);
  });
  await page.setInputFiles('#bench-file', path);
  const { ms, ok } = await page.evaluate(async (name) => {
    const xml = await (document.getElementById('bench-file') as HTMLInputElement).files![0]!.text();
    const t0 = performance.now();
    const opened = (window as unknown as { playground: { loadSceneXML(t: string, n: string): boolean } }).playground.loadSceneXML(xml, name);
    return { ms: performance.now() - t0, ok: opened };
  }, name);
  if (!ok) throw new Error(`${path} did not open`);
  return ms;
}
