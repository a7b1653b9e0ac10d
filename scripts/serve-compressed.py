#!/usr/bin/env python3
"""Serve dist/ on 127.0.0.1 with compressed responses, as a static host does.

For a request whose Accept-Encoding allows it, a compressible file (html, js, wasm,
css, svg, json, txt) is sent brotli-encoded when the `brotli` module is installed and
the client accepts `br`, else gzip-encoded (level 9, Python's stdlib), with
`Content-Encoding`, `Vary: Accept-Encoding` and the compressed `Content-Length`.
Compressed bodies are cached in memory by (path, mtime, encoding). Everything else is
served as `python3 -m http.server` serves it. `.wasm` is sent as `application/wasm`
(streaming compilation needs that type).

    python3 scripts/serve-compressed.py [--port 8108] [--dir dist] [--no-brotli]
"""

import argparse
import functools
import gzip
import http.server
import os
import sys

try:
    import brotli  # type: ignore[import-not-found]
except ImportError:  # the stdlib has no brotli: gzip only
    brotli = None

COMPRESSIBLE = (".html", ".js", ".mjs", ".wasm", ".css", ".svg", ".json", ".txt", ".webmanifest")
_CACHE: dict = {}


def accepted(header: str) -> set:
    """The codings of an Accept-Encoding header that are not refused with q=0."""
    out = set()
    for part in header.split(","):
        name, _, params = part.strip().partition(";")
        q = params.strip()
        if q.startswith("q=") and float(q[2:] or 0) == 0.0:
            continue
        if name:
            out.add(name.strip().lower())
    return out


def compress(path: str, mtime: float, coding: str) -> bytes:
    key = (path, mtime, coding)
    if key not in _CACHE:
        with open(path, "rb") as f:
            raw = f.read()
        if coding == "br":
            _CACHE[key] = brotli.compress(raw, quality=11)
        else:
            _CACHE[key] = gzip.compress(raw, compresslevel=9, mtime=0)
    return _CACHE[key]


class Handler(http.server.SimpleHTTPRequestHandler):
    """SimpleHTTPRequestHandler plus Content-Encoding for compressible files."""

    use_brotli = brotli is not None
    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
        ".mjs": "text/javascript",
    }

    def send_head(self):
        path = self.translate_path(self.path)
        if os.path.isdir(path):
            if not self.path.split("?", 1)[0].endswith("/"):
                return super().send_head()  # the base class redirects to `path/`
            path = os.path.join(path, "index.html")
        codings = accepted(self.headers.get("Accept-Encoding", ""))
        coding = None
        if path.endswith(COMPRESSIBLE) and os.path.isfile(path):
            if self.use_brotli and "br" in codings:
                coding = "br"
            elif "gzip" in codings:
                coding = "gzip"
        if coding is None:
            return super().send_head()
        st = os.stat(path)
        body = compress(path, st.st_mtime, coding)
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Encoding", coding)
        self.send_header("Vary", "Accept-Encoding")
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Last-Modified", self.date_time_string(int(st.st_mtime)))
        self.end_headers()
        return _Body(body)

    def log_message(self, format, *args):  # noqa: A002 - the base class's name
        if os.environ.get("SERVE_LOG"):
            super().log_message(format, *args)


class _Body:
    """A file-like view of a bytes body for SimpleHTTPRequestHandler.copyfile."""

    def __init__(self, data: bytes):
        self.data = data
        self.done = False

    def read(self, n=-1):
        if self.done:
            return b""
        self.done = True
        return self.data

    def close(self):
        pass


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--port", type=int, default=8108)
    ap.add_argument("--dir", default=os.path.join(os.path.dirname(__file__), "..", "dist"))
    ap.add_argument("--no-brotli", action="store_true", help="gzip only")
    a = ap.parse_args(argv)
    if not os.path.isfile(os.path.join(a.dir, "index.html")):
        print(f"serve-compressed: {a.dir}/index.html is missing: run `trunk build --release`", file=sys.stderr)
        return 2
    Handler.use_brotli = brotli is not None and not a.no_brotli
    handler = functools.partial(Handler, directory=a.dir)
    with http.server.ThreadingHTTPServer(("127.0.0.1", a.port), handler) as srv:
        enc = "br, gzip" if Handler.use_brotli else "gzip"
        print(f"serving {os.path.abspath(a.dir)} on http://127.0.0.1:{a.port}/ ({enc})", flush=True)
        srv.serve_forever()
    return 0


if __name__ == "__main__":
    sys.exit(main())
