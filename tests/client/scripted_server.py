"""A tiny real HTTP server (stdlib ``http.server`` in a thread) that answers from a script.

Used to put the SDK's retry, timeout and error-mapping policy against real sockets without the
fourrc server: each request gets the next scripted answer (the last one repeats) and is recorded
with its arrival time and fully read body.
"""

from __future__ import annotations

import json
import threading
import time
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer


@dataclass
class Answer:
    status: int = 200
    body: object = None  # dict/list: sent as JSON; bytes: sent as is
    headers: dict = field(default_factory=dict)
    delay_s: float = 0.0  # sleep before answering (for timeouts)


@dataclass
class Received:
    method: str
    path: str
    headers: dict
    body: bytes
    at: float


class ScriptedServer:
    def __init__(self, answers: list[Answer]):
        self.answers = list(answers)
        self.received: list[Received] = []
        self._lock = threading.Lock()
        outer = self

        class Handler(BaseHTTPRequestHandler):
            protocol_version = "HTTP/1.1"

            def log_message(self, *args):  # quiet
                pass

            def _body(self) -> bytes:
                if self.headers.get("Transfer-Encoding", "").lower() == "chunked":
                    out = bytearray()
                    while True:
                        size = int(self.rfile.readline().split(b";")[0].strip() or b"0", 16)
                        if size == 0:
                            while self.rfile.readline() not in (b"\r\n", b"\n", b""):
                                pass
                            return bytes(out)
                        out += self.rfile.read(size)
                        self.rfile.readline()
                n = int(self.headers.get("Content-Length") or 0)
                return self.rfile.read(n) if n else b""

            def _handle(self):
                body = self._body()
                with outer._lock:
                    outer.received.append(Received(self.command, self.path, dict(self.headers), body, time.monotonic()))
                    index = min(len(outer.received) - 1, len(outer.answers) - 1)
                    answer = outer.answers[index]
                if answer.delay_s:
                    time.sleep(answer.delay_s)
                payload = answer.body
                ctype = "application/json"
                if isinstance(payload, (bytes, bytearray)):
                    data, ctype = bytes(payload), "application/octet-stream"
                elif payload is None:
                    data = b""
                else:
                    data = json.dumps(payload).encode()
                self.send_response(answer.status)
                headers = {"Content-Type": ctype, **answer.headers}
                for k, v in headers.items():
                    self.send_header(k, v)
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

            do_GET = do_POST = do_DELETE = do_PUT = _handle

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}"
        self._thread = threading.Thread(target=self.httpd.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)

    def __enter__(self) -> ScriptedServer:
        self._thread.start()
        return self

    def __exit__(self, *exc) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
        self._thread.join(5)

    @property
    def attempts(self) -> int:
        return len(self.received)
