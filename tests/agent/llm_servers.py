"""Real HTTP servers on 127.0.0.1 speaking the OpenAI chat-completions and Anthropic messages
protocols, with a scripted "model": each test queues the answers (or behaviours) it wants."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


class ScriptedLLMServer:
    """``kind`` = "openai" (POST /v1/chat/completions) or "anthropic" (POST /v1/messages).

    ``queue`` items: a dict (the model's JSON answer), a str (raw model text), or one of
    ("sleep", seconds), ("http", status, body), ("raw", body_bytes) for transport faults.
    Every request body received is kept in ``requests``.
    """

    def __init__(self, kind: str):
        self.kind = kind
        self.queue: list[Any] = []
        self.requests: list[dict] = []
        self.headers: list[dict] = []
        srv = self

        class H(BaseHTTPRequestHandler):
            def log_message(self, *a):  # keep test output quiet
                pass

            def do_POST(self):
                n = int(self.headers.get("Content-Length", "0"))
                body = json.loads(self.rfile.read(n) or b"{}")
                srv.requests.append(body)
                srv.headers.append(dict(self.headers))
                path_ok = self.path.endswith("/chat/completions") if srv.kind == "openai" else self.path.endswith("/v1/messages")
                if not path_ok:
                    return self._send(404, b'{"error": "not found"}')
                item = srv.queue.pop(0) if srv.queue else {"schema": None, "ambiguous": True, "explanation": "empty queue"}
                if isinstance(item, tuple) and item[0] == "sleep":
                    time.sleep(item[1])
                    item = item[2] if len(item) > 2 else {"schema": None}
                if isinstance(item, tuple) and item[0] == "http":
                    return self._send(item[1], item[2].encode())
                if isinstance(item, tuple) and item[0] == "raw":
                    return self._send(200, item[1])
                content = item if isinstance(item, str) else json.dumps(item)
                if srv.kind == "openai":
                    resp = {"id": "x", "object": "chat.completion", "model": body.get("model"),
                            "choices": [{"index": 0, "finish_reason": "stop",
                                         "message": {"role": "assistant", "content": content}}]}
                else:
                    blocks = ([{"type": "tool_use", "id": "t1", "name": body["tools"][0]["name"], "input": item}]
                              if isinstance(item, dict) else [{"type": "text", "text": content}])
                    resp = {"id": "m", "type": "message", "role": "assistant", "model": body.get("model"),
                            "content": blocks, "stop_reason": "tool_use"}
                self._send(200, json.dumps(resp).encode())

            def _send(self, code, payload: bytes):
                try:
                    self.send_response(code)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(payload)))
                    self.end_headers()
                    self.wfile.write(payload)
                except (BrokenPipeError, ConnectionResetError):
                    pass  # the client timed out and left

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), H)
        self.httpd.daemon_threads = True
        self.thread = threading.Thread(target=self.httpd.serve_forever, daemon=True)

    @property
    def url(self) -> str:
        return f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"

    def __enter__(self):
        self.thread.start()
        return self

    def __exit__(self, *exc):
        self.httpd.shutdown()
        self.httpd.server_close()
        self.thread.join(timeout=5)
