#!/usr/bin/python3
"""scripts/gallery_page.py: sections in order, captions shown whole and escaped (the turbulence
caption's |noise(f p)| once ended its figure early), each image's own source, and a library
texture's source with a link into the editor."""
import html.parser
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
S = "\x1f"


class Page(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.tags, self.captions, self.images, self.headings, self.links = [], [], [], [], []
        self.text = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag in ("figcaption", "h2"):
            self.text = ""
        if tag == "img":
            self.images.append(a["src"])
        if tag == "a" and "href" in a:
            self.links.append(a["href"])

    def handle_endtag(self, tag):
        if tag == "figcaption":
            self.captions.append(self.text)
            self.text = None
        if tag == "h2":
            self.headings.append(self.text)
            self.text = None

    def handle_data(self, data):
        if self.text is not None:
            self.text += data


def main():
    turbulence = "Turbulence: sum |noise(f p)| / f over f = 1, 2, 4, ... <&>"
    lines = [f"#section{S}Noise",
             f"turbulence{S}{turbulence}{S}proctex noise --fractal turbulence -o turbulence.png{S}turbulence_spectrum.png{S}",
             f"#section{S}Textures",
             f"marble{S}Marble{S}proctex bake examples/textures/marble.ptl --size 256x256 -o marble.png{S}{S}"]
    with tempfile.TemporaryDirectory() as tmp:
        entries = os.path.join(tmp, "entries.txt")
        with open(entries, "w") as f:
            f.write("\n".join(lines) + "\n")
        out = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts", "gallery_page.py"), tmp, entries, ROOT],
                             check=True, capture_output=True, text=True).stdout
    page = Page()
    page.feed(out)
    failures = []

    def check(cond, what):
        print(("ok " if cond else "FAIL ") + what)
        if not cond:
            failures.append(what)

    check(page.headings == ["Noise", "Textures"], f"sections in order: {page.headings}")
    check(page.captions == [turbulence, "Marble"], f"captions whole: {page.captions}")
    check(page.images == ["turbulence.png", "turbulence_spectrum.png", "marble.png"], f"image sources: {page.images}")
    check(any("?texture=marble.ptl" in l for l in page.links), "marble links into the editor")
    check("Marble, as Ken Perlin made it" in out, "marble's source is on the page")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
