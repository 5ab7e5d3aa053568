#!/usr/bin/python3
"""The gallery page: scripts/gallery's entries as sections of captioned thumbnails, each with the
command that made it and, for a texture of the library, its source and a link into the live
editor. Everything shown is HTML-escaped (captions hold |, < and &).

  gallery_page.py OUT_DIR ENTRIES_FILE ROOT > index.html
Entries: one per line, fields separated by the unit separator (0x1f): name, caption, command,
spectrum image, display mode (empty, tile, strip, synth: exemplar and result, pair: one
image of two pictures side by side); "#section" and a title start a section.
"""
import glob
import html
import os
import re
import sys

EDITOR_PORT = 8765
STYLE = """
body { font-family: system-ui, sans-serif; margin: 0; background: #f3f3f1; color: #222; }
header { padding: 1.2em 2em; background: #222; color: #eee; }
header a { color: #9cf; }
nav { padding: 0.6em 2em; background: #e6e6e2; position: sticky; top: 0; z-index: 1; }
nav a { margin-right: 1.2em; color: #225; }
section { padding: 0 2em 1em; scroll-margin-top: 2.5em; }
h2 { border-bottom: 1px solid #ccc; padding-top: 1em; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(280px, 1fr)); gap: 1em; }
figure { margin: 0; background: #fff; padding: 0.8em; border-radius: 4px; box-shadow: 0 1px 2px #0002; }
figure img, .tile { max-width: 100%; image-rendering: auto; }
figure.wide { grid-column: 1 / -1; }
figure.pair { grid-column: span 2; }
figcaption { font-weight: 600; margin: 0.3em 0; }
details { font-size: 12px; margin-top: 0.4em; }
code, pre { font-size: 12px; white-space: pre-wrap; word-break: break-word; }
.spectrum { height: 120px; }
"""


def read_entries(path):
    sections = []
    with open(path, encoding="utf-8") as f:
        for line in f:
            fields = line.rstrip("\n").split("\x1f")
            if fields[0] == "#section":
                sections.append((fields[1], []))
                continue
            fields += [""] * (5 - len(fields))
            if not sections:
                sections.append(("Pictures", []))
            sections[-1][1].append(dict(zip(["name", "caption", "command", "spectrum", "mode"], fields[:5])))
    return [(title, entries) for title, entries in sections if entries]


def anchor(title):
    return re.sub(r"[^a-z0-9]+", "-", title.lower()).strip("-")


def figure(out_dir, root, e):
    name, mode = e["name"], e["mode"]
    esc = html.escape
    parts = []
    kind = "wide" if mode in ("strip", "synth") else "pair" if mode == "pair" else ""
    parts.append(f'<figure id="{esc(os.path.basename(name))}"{f" class={kind}" if kind else ""}>')
    parts.append(f"<figcaption>{esc(e['caption'])}</figcaption>")
    if mode == "strip":
        for frame in sorted(glob.glob(os.path.join(out_dir, f"{name}_[0-9]*.png"))):
            parts.append(f'<img src="{esc(os.path.basename(frame))}" alt="" loading="lazy">')
    elif mode == "synth":
        parts.append(f'<img src="{esc(name)}_exemplar.png" alt="exemplar" loading="lazy"> '
                     f'<img src="{esc(name)}.png" alt="{esc(e["caption"])}" loading="lazy">')
    elif mode == "tile":
        parts.append(f'<div class="tile" style="width:256px;height:256px;background:url({esc(name)}.png) repeat"></div>')
    else:
        parts.append(f'<img src="{esc(name)}.png" alt="{esc(e["caption"])}" loading="lazy">')
    if e["spectrum"]:
        parts.append(f'<br><img class="spectrum" src="{esc(e["spectrum"])}" alt="power spectrum" loading="lazy">')
    parts.append(f"<details><summary>command</summary><code>{esc(e['command'])}</code></details>")
    texture = re.search(r"examples/textures/([A-Za-z0-9_]+\.ptl)", e["command"])
    if texture:
        path = os.path.join(root, "examples", "textures", texture.group(1))
        if os.path.exists(path):
            with open(path, encoding="utf-8") as f:
                source = f.read()
            parts.append(f"<details><summary>texture source ({esc(texture.group(1))})</summary><pre>{esc(source)}</pre>"
                         f'<a href="http://127.0.0.1:{EDITOR_PORT}/?texture={esc(texture.group(1))}">open in the live editor</a>'
                         f" (while <code style=display:inline>proctex serve --root examples/textures</code> runs)</details>")
    parts.append("</figure>")
    return "\n".join(parts)


def main():
    out_dir, entries_path, root = sys.argv[1:4]
    sections = read_entries(entries_path)
    esc = html.escape
    print('<!doctype html><html lang="en"><head><meta charset="utf-8"><title>proctex gallery</title>')
    print(f"<style>{STYLE}</style></head><body>")
    print("<header><h1>proctex gallery</h1><p>Every picture here was made by the command under it; "
          "a texture's source opens in the live editor (<code style=display:inline>proctex serve</code>).</p></header>")
    print("<nav>" + "".join(f'<a href="#{anchor(t)}">{esc(t)}</a>' for t, _ in sections) + "</nav>")
    for title, entries in sections:
        print(f'<section id="{anchor(title)}"><h2>{esc(title)}</h2><div class="grid">')
        for e in entries:
            print(figure(out_dir, root, e))
        print("</div></section>")
    print("</body></html>")


if __name__ == "__main__":
    main()
