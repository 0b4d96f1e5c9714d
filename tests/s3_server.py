"""A real S3-compatible HTTP server for the tests: moto's server on 127.0.0.1, in its own process.

Run as a script it serves until killed and prints its port; ``S3Server`` starts and stops it and
creates an IAM user whose keys the tests use (moto then checks every request's credentials, so a
wrong key is refused as by a real store).

Writes are serialised: moto's PutObject checks ``If-None-Match: *`` / ``If-Match`` and then stores
the object as two unlocked steps, so two racing conditional PUTs of the same key in its threaded
server can both succeed. Real S3, MinIO and R2 make that check atomic, and delta-rs's commit
protocol relies on it (a commit is a put-if-absent of ``_delta_log/<version>.json``). Serialising
mutating requests gives the test server the same contract; reads stay concurrent.
(``serialise_writes=False`` serves moto as it comes, for ``benchmarks/lake_s3_writers.py --unserialised``.)
"""

from __future__ import annotations

import os
import subprocess
import sys
import threading
import time
import uuid
from dataclasses import dataclass, field

#: requests before moto starts checking credentials: create the user, its key and its policy
_SETUP_ACTIONS = 3
_POLICY = '{"Version": "2012-10-17", "Statement": [{"Effect": "Allow", "Action": "*", "Resource": "*"}]}'


def _serve(serialise: bool = True) -> None:  # pragma: no cover - runs in the server process
    from werkzeug.serving import make_server

    from moto.moto_server.werkzeug_app import DomainDispatcherApplication, MotoRequestHandler, create_backend_app

    app = DomainDispatcherApplication(create_backend_app)
    lock = threading.Lock()

    def serialised_writes(environ, start_response):
        if serialise and environ.get("REQUEST_METHOD") in ("PUT", "POST", "DELETE"):
            with lock:
                return list(app(environ, start_response))
        return app(environ, start_response)

    srv = make_server("127.0.0.1", 0, serialised_writes, threaded=True, request_handler=MotoRequestHandler)
    print(srv.server_address[1], flush=True)
    srv.serve_forever()


@dataclass
class S3Server:
    """A moto S3 server process on 127.0.0.1 and an IAM user's keys (``start()``/``stop()``)."""

    region: str = "us-east-1"
    serialise_writes: bool = True
    log_path: str | None = None  # the server's request log (one line per request, with its status)
    endpoint: str = ""
    access_key: str = ""
    secret_key: str = ""
    proc: subprocess.Popen | None = field(default=None, repr=False)

    def start(self, timeout_s: float = 60) -> "S3Server":
        """Start the server and create the IAM user; stop it and raise ``RuntimeError`` if it does not
        print its port within ``timeout_s`` s, or if the IAM setup fails."""
        env = {**os.environ, "INITIAL_NO_AUTH_ACTION_COUNT": str(_SETUP_ACTIONS), "MOTO_CALL_RESET_API": "false"}
        argv = [sys.executable, __file__] + ([] if self.serialise_writes else ["--unserialised"])
        self._log = open(self.log_path, "ab") if self.log_path else None
        self.proc = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=self._log or subprocess.DEVNULL, text=True,
                                     env=env)
        got: list[str] = []
        reader = threading.Thread(target=lambda: got.append(self.proc.stdout.readline().strip()), daemon=True)
        reader.start()
        reader.join(timeout_s)  # a hung start must not block the test session forever
        line = got[0] if got else ""
        if not line.isdigit():
            self.stop()
            raise RuntimeError(f"moto server did not print its port within {timeout_s:g} s")
        self.endpoint = f"http://127.0.0.1:{int(line)}"
        try:
            iam = self.client("iam", "setup", "setup")
            iam.create_user(UserName="lucid")
            key = iam.create_access_key(UserName="lucid")["AccessKey"]
            iam.put_user_policy(UserName="lucid", PolicyName="all", PolicyDocument=_POLICY)
        except BaseException:
            self.stop()
            raise
        self.access_key, self.secret_key = key["AccessKeyId"], key["SecretAccessKey"]
        return self

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait(10)
        if self.proc is not None and self.proc.stdout is not None:
            self.proc.stdout.close()
        self.proc = None
        if getattr(self, "_log", None) is not None:
            self._log.close()
            self._log = None

    def client(self, service: str = "s3", key: str | None = None, secret: str | None = None):
        import boto3

        return boto3.client(service, endpoint_url=self.endpoint, region_name=self.region,
                            aws_access_key_id=key or self.access_key, aws_secret_access_key=secret or self.secret_key)

    def new_bucket(self) -> str:
        """Create a fresh bucket; return its name."""
        name = f"lucid-{uuid.uuid4().hex[:12]}"
        self.client().create_bucket(Bucket=name)
        return name

    def storage_options(self, **over: str) -> dict[str, str]:
        """delta-rs storage options for this server (``over`` replaces or adds keys)."""
        opts = {"AWS_ENDPOINT_URL": self.endpoint, "AWS_ACCESS_KEY_ID": self.access_key,
                "AWS_SECRET_ACCESS_KEY": self.secret_key, "AWS_REGION": self.region, "AWS_ALLOW_HTTP": "true"}
        opts.update(over)
        return opts


class LakeAt:
    """Where a test's lake lives: ``uri`` and delta-rs ``options`` (None for a local folder)."""

    def __init__(self, kind: str, uri: str, options: dict | None):
        self.kind, self.uri, self.options = kind, uri, options

    def lake(self, **kw):
        from lucid_core.lake import Lake

        return Lake(self.uri, self.options, **kw)

    def sets(self) -> list[str]:
        """``--set`` strings that point a LUCID config at this lake."""
        out = [f'pipeline.lake_root="{self.uri}"']
        if self.options:  # a TOML inline table
            out.append("pipeline.lake_storage_options={" + ", ".join(f'{k} = "{v}"' for k, v in self.options.items()) + "}")
        return out


if __name__ == "__main__":
    _serve(serialise="--unserialised" not in sys.argv)
