// Screenshots of the page for ./run main (scripts/main-job.sh), through a
// running gateway: the loaded part with its boundary preview, two controls
// placed by clicking, and the streamed mesh coloured by quality.
//   node client/web/scripts/screenshots.mjs URL OUT_DIR
import { join } from "node:path";
import { clickWorld, launchBrowser, loadPart, openPage, repoDir, settle } from "../test/harness.mjs";

const [url, out] = process.argv.slice(2);
if (!url || !out) {
  console.error("usage: node screenshots.mjs URL OUT_DIR");
  process.exit(2);
}
const browser = await launchBrowser({ width: 1500, height: 900 });
try {
  const { page, errors } = await openPage({ browser, url });
  const shots = [];
  const shot = async (name) => {
    const path = join(out, name);
    await page.screenshot({ path });
    shots.push(path);
  };
  await loadPart(page, join(repoDir, "tests/data/box.msh"));
  await shot("web_1_part.png");
  await settle(page, () => clickWorld(page, [60, 0, 20])); // a corner: snaps to the vertex
  await settle(page, () => clickWorld(page, [30, 20, 20])); // the top face's centre
  await page.fill('.control[data-index="1"] input[data-field="radius"]', "6");
  await settle(page, () => page.press('.control[data-index="1"] input[data-field="radius"]', "Enter"));
  await shot("web_2_controls.png");
  await settle(page, () => page.click("#mesh"));
  await page.selectOption("#colour-by", "quality");
  await shot("web_3_mesh.png");
  if (errors.length) throw new Error(`the page threw: ${errors.join("; ")}`);
  for (const path of shots) console.log(path);
} finally {
  await browser.closeAll();
}
