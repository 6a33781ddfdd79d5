import type { Page } from 'playwright-core';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4335);
});
afterAll(async () => {
  await app?.stop();
});

interface Violation {
  id: string;
  help: string;
  nodes: string[];
}

/** The WCAG 2.1 A and AA violations axe-core finds on the page as it is now, with the elements each is about. */
async function audit(page: Page): Promise<Violation[]> {
  await settle(page);
  await page.addScriptTag({ path: 'node_modules/axe-core/axe.min.js' });
  return page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(context: Document, options: object): Promise<{ violations: { id: string; help: string; nodes: { target: string[] }[] }[] }> } }).axe;
    const result = await axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } });
    return result.violations.map((v) => ({ id: v.id, help: v.help, nodes: v.nodes.map((n) => n.target.join(' ')) }));
  });
}

describe('accessibility (axe-core, WCAG 2.1 A and AA)', () => {
  it('the editor as opened has no violations', async () => {
    const page = await app.open({ bypassCSP: true });
    expect(await audit(page)).toEqual([]);
  });

  it('with the graph editor open, showing the ball\'s curves', async () => {
    const page = await app.open({ bypassCSP: true });
    await pg(page, (p) => p.select([2]));
    await page.getByRole('menuitem', { name: 'View' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Graph Editor' }).click();
    await page.getByRole('treeitem', { name: 'Ball Translate Y' }).waitFor();
    expect(await audit(page)).toEqual([]);
  });

  it('with the dope sheet open', async () => {
    const page = await app.open({ bypassCSP: true });
    await pg(page, (p) => p.select([2]));
    await page.getByRole('menuitem', { name: 'View' }).click();
    await page.getByRole('menuitemcheckbox', { name: 'Dope Sheet' }).click();
    await page.getByRole('application', { name: 'Keys' }).waitFor();
    expect(await audit(page)).toEqual([]);
  });

  it('with a dialog open: Preferences, Export Frames, Export Video and Render Settings', async () => {
    const page = await app.open({ bypassCSP: true });
    await page.getByRole('menuitem', { name: 'Edit' }).click();
    await page.getByRole('menuitem', { name: 'Preferences…' }).click();
    await page.getByRole('dialog', { name: 'Preferences' }).waitFor();
    expect(await audit(page)).toEqual([]);
    await page.keyboard.press('Escape');
    await page.getByRole('menuitem', { name: 'Render' }).click();
    await page.getByRole('menuitem', { name: 'Export Frames…' }).click();
    await page.getByRole('dialog', { name: 'Export frames' }).waitFor();
    expect(await audit(page)).toEqual([]);
    await page.getByRole('dialog', { name: 'Export frames' }).getByRole('button', { name: 'Close' }).click();
    for (const [entry, title] of [['Export Video…', 'Export video'], ['Render Settings…', 'Render settings']]) {
      await page.getByRole('menuitem', { name: 'Render' }).click();
      await page.getByRole('menuitem', { name: entry! }).click();
      await page.getByRole('dialog', { name: title! }).waitFor();
      expect(await audit(page)).toEqual([]);
      await page.keyboard.press('Escape');
      await page.getByRole('dialog', { name: title! }).waitFor({ state: 'detached' });
    }
  });

  it('with the help overlay open, and with a context menu open', async () => {
    const page = await app.open({ bypassCSP: true });
    await page.keyboard.press('?');
    await page.getByRole('dialog', { name: /^Keyboard shortcuts/ }).waitFor();
    expect(await audit(page)).toEqual([]);
    await page.keyboard.press('Escape');
    await settle(page);
    const ball = await pg(page, (p) => p.screenPosition(2)!);
    await page.mouse.click(ball.x, ball.y - 15, { button: 'right' });
    await page.getByRole('menu', { name: 'Ball' }).waitFor();
    expect(await audit(page)).toEqual([]);
  });
});
