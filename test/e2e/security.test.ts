import { readFileSync } from 'node:fs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { pg, settle, startApp } from './app.js';

let app: Awaited<ReturnType<typeof startApp>>;
beforeAll(async () => {
  app = await startApp(4314);
});
afterAll(async () => {
  await app?.stop();
});

describe('content security policy', () => {
  it('the built app ships a policy without unsafe-eval or inline scripts', () => {
    const html = readFileSync('dist/app/index.html', 'utf8');
    const policy = /<meta http-equiv="Content-Security-Policy" content="([^"]+)"/.exec(html)?.[1]?.replace(/&#39;/g, "'");
    expect(policy).toBeDefined();
    expect(policy).toContain("script-src 'self'");
    expect(policy).not.toMatch(/unsafe-eval|unsafe-inline/);
    // Every script is a file of the app.
    for (const script of html.match(/<script\b[^>]*>[\s\S]*?<\/script>/g) ?? []) {
      expect(script).toMatch(/ src="\/assets\/[^"]+\.js"/);
      expect(script).toMatch(/><\/script>$/);
    }
  });

  it('and works under it: no violation while creating, playing and opening the help', async () => {
    const page = await app.open();
    await page.evaluate(() => {
      const w = window as unknown as { violations: string[] };
      w.violations = [];
      document.addEventListener('securitypolicyviolation', (e) => w.violations.push(`${e.violatedDirective} ${e.blockedURI}`));
    });
    await page.getByRole('menuitem', { name: 'Create' }).click();
    await page.getByRole('menuitem', { name: 'Teapot' }).click();
    await page.keyboard.press('Space');
    await page.waitForTimeout(300);
    await page.keyboard.press('Space');
    await page.keyboard.press('?');
    await page.keyboard.press('Escape');
    await settle(page);
    expect(await page.evaluate(() => (window as unknown as { violations: string[] }).violations)).toEqual([]);
    expect(await pg(page, (p) => p.getSceneXML())).toContain('Type="Teapot"');
    expect(app.errors).toEqual([]);
  });
});

describe('names from files are text', () => {
  it('shows markup and script in names literally and runs nothing', async () => {
    const page = await app.open();
    const hostile = '<img src=x onerror="window.pwned=1"><script>window.pwned=2</script>&amp;';
    const xml = (await pg(page, (p) => p.getSceneXML())).replace(
      'Name="Ball"',
      `Name="${hostile.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;')}"`,
    );
    expect(await pg(page, (p, t) => p.loadSceneXML(t), xml)).toBe(true);
    await pg(page, (p) => p.select([2]));
    await settle(page);
    const option = page.getByRole('tree', { name: 'Objects' }).getByRole('treeitem').nth(1);
    expect(await option.textContent()).toContain(hostile);
    expect(await page.getByRole('textbox', { name: 'Name' }).inputValue()).toBe(hostile);
    expect(await page.locator('.panel img, .panel script').count()).toBe(0);
    expect(await page.evaluate(() => (window as unknown as { pwned?: number }).pwned)).toBeUndefined();
  });
});
