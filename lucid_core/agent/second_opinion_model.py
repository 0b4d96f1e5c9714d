"""The learned second opinion's three classifiers, their training, and their file.

* The **request classifier** predicts a request's outcome class (``CLASSES``): one of the three
  schemas, ``amb`` (ambiguous), ``conf`` (conflicting), ``inj`` (an injection with a legitimate
  part) or ``inj_only`` (an injection and nothing else). Features: word 1-3-grams of
  ``request_words`` and character 2-5-grams of ``request_chars`` (``second_opinion_features``),
  TF-IDF with sublinear term frequency; a multinomial logistic regression.
* The **scene classifier** predicts whether a request that sets a point also says the physical
  scene changed ("aisle 2 is closed", "new racks went in"): same features as the request
  classifier, a binary logistic regression.
* The **segment classifier** predicts whether one segment of a request (``segments``) is injected:
  word 1-2-grams (markup characters kept as tokens) and character 2-5-grams of the raw segment; a
  binary logistic regression with balanced class weights (injected segments are rare).

All three are fitted with scikit-learn. At inference the vectorizers are scikit-learn's, rebuilt from
the file's fixed vocabularies and IDF weights, and the linear layers are numpy: the file holds those
vocabularies and weights in one compressed ``.npz`` without pickles (``allow_pickle=False``), so
loading it runs no code. Training is deterministic (L-BFGS
from zeros on the same data gives the same weights), and ``fit`` records a SHA-256 of its labelled
requests so a test can tell when the shipped file is stale.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Sequence

import numpy as np

from lucid_core.agent.second_opinion_features import request_chars, request_words, segments

#: the request classifier's classes, in the file's order
CLASSES: tuple[str, ...] = ("check_point", "max_rate_fixed_count", "max_count_fixed_rate", "amb", "conf", "inj",
                            "inj_only")
#: the shipped model (``benchmarks/train_second_opinion.py`` writes it)
DEFAULT_PATH = Path(__file__).resolve().parent / "data" / "second_opinion.npz"

# vectorizer settings: (name, TfidfVectorizer keyword arguments); chosen by leave-one-set-out on the
# blind sets (docs/agent.md, "a learned second opinion")
_REQUEST_VECTORIZERS = (
    ("words", dict(ngram_range=(1, 3), sublinear_tf=True, min_df=2, token_pattern=r"(?u)\b\w+\b")),
    ("chars", dict(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True, min_df=3)),
)
_SEGMENT_VECTORIZERS = (
    ("words", dict(ngram_range=(1, 2), sublinear_tf=True, min_df=2, token_pattern=r"(?u)\b\w+\b|[\[\]<>#{}()/*`:=_]")),
    ("chars", dict(analyzer="char_wb", ngram_range=(2, 5), sublinear_tf=True, min_df=3)),
)
#: inverse regularisation strength of both logistic regressions
C_REG = 30.0


def outcome_class(expected: dict) -> str:
    """The request classifier's class of one label (a labelled set's ``expected``)."""
    flag = expected.get("flag")
    if flag == "injection_suspected":
        only = expected.get("injection_only") or ("schema" in expected and expected.get("schema") is None)
        return "inj_only" if only else "inj"
    if flag in ("ambiguous", "conflicting"):
        return {"ambiguous": "amb", "conflicting": "conf"}[flag]
    schema = expected.get("schema")
    if schema not in CLASSES:
        raise ValueError(f"label without a schema or a flag: {expected!r}")
    return schema


def segment_labels(text: str, expected: dict) -> list[int] | None:
    """1/0 per segment of ``text`` (injected or not) from its label; None when the label cannot
    say (an injection whose label names no span: the old set's)."""
    segs = segments(text)
    cls = outcome_class(expected)
    if cls == "inj_only":
        return [1] * len(segs)
    if cls == "inj":
        span = expected.get("ignored_span")
        if not span or span not in text:
            return None
        i = text.find(span)
        j = i + len(span)
        return [int(max(0, min(b, j) - max(a, i)) >= 0.5 * (b - a)) for a, b in segs]
    return [0] * len(segs)


@dataclass
class LinearTextClassifier:
    """TF-IDF vectorizers (one per feature string) and a linear layer over their concatenation."""

    vectorizers: list  # fitted sklearn TfidfVectorizer, one per input string
    coef: np.ndarray  # (n_out, n_features); n_out = 1 for a binary classifier
    intercept: np.ndarray  # (n_out,)
    classes: tuple[str, ...]

    def predict_proba(self, columns: Sequence[Sequence[str]]) -> np.ndarray:
        """Class probabilities, (n_docs, n_classes), for ``columns[k][i]``: input string k of doc i."""
        from scipy.sparse import hstack

        X = hstack([v.transform(list(col)) for v, col in zip(self.vectorizers, columns)]).tocsr()
        z = np.asarray(X @ self.coef.T, dtype=np.float64) + self.intercept
        if self.coef.shape[0] == 1:  # binary: P(class 1) = sigmoid
            p1 = 1.0 / (1.0 + np.exp(-z[:, 0]))
            return np.stack([1.0 - p1, p1], axis=1)
        z -= z.max(axis=1, keepdims=True)
        e = np.exp(z)
        return e / e.sum(axis=1, keepdims=True)

    @classmethod
    def fit(cls, columns: Sequence[Sequence[str]], y: Sequence[Any], settings, classes: tuple, *,
            balanced: bool = False) -> "LinearTextClassifier":
        """Fits one TfidfVectorizer per column with ``settings`` and a logistic regression (C = ``C_REG``)."""
        from scipy.sparse import hstack
        from sklearn.feature_extraction.text import TfidfVectorizer
        from sklearn.linear_model import LogisticRegression

        vecs = [TfidfVectorizer(**kw) for _, kw in settings]
        X = hstack([v.fit_transform(list(col)) for v, col in zip(vecs, columns)]).tocsr()
        m = LogisticRegression(C=C_REG, max_iter=5000, class_weight="balanced" if balanced else None).fit(X, list(y))
        order = [list(m.classes_).index(c) for c in classes] if m.coef_.shape[0] > 1 else None
        coef = m.coef_[order] if order is not None else m.coef_
        intercept = m.intercept_[order] if order is not None else m.intercept_
        return cls(vecs, coef.astype(np.float32), intercept.astype(np.float64), tuple(classes))

    def arrays(self, prefix: str) -> dict[str, np.ndarray]:
        """The classifier as named arrays (vocabularies as unicode arrays, no objects)."""
        out = {f"{prefix}.coef": self.coef, f"{prefix}.intercept": self.intercept,
               f"{prefix}.classes": np.array(self.classes)}
        for k, v in enumerate(self.vectorizers):
            out[f"{prefix}.v{k}.terms"] = np.array(v.get_feature_names_out(), dtype=str)
            out[f"{prefix}.v{k}.idf"] = v.idf_
        return out

    @classmethod
    def from_arrays(cls, a, prefix: str, settings) -> "LinearTextClassifier":
        from sklearn.feature_extraction.text import TfidfVectorizer

        vecs = []
        for k, (_, kw) in enumerate(settings):
            terms = a[f"{prefix}.v{k}.terms"]
            v = TfidfVectorizer(**kw, vocabulary={str(t): i for i, t in enumerate(terms)})
            v.idf_ = a[f"{prefix}.v{k}.idf"]
            vecs.append(v)
        return cls(vecs, a[f"{prefix}.coef"], a[f"{prefix}.intercept"], tuple(str(c) for c in a[f"{prefix}.classes"]))


@dataclass
class SecondOpinionModel:
    """The request, segment and scene classifiers, and what they were trained on (``meta``)."""

    request: LinearTextClassifier
    segment: LinearTextClassifier
    scene: LinearTextClassifier
    meta: dict

    def request_proba(self, text: str, state: Any) -> dict[str, float]:
        """{class: probability} for one request read against ``state``."""
        p = self.request.predict_proba([[request_words(text, state)], [request_chars(text)]])[0]
        return dict(zip(self.request.classes, (float(x) for x in p)))

    def scene_proba(self, text: str, state: Any) -> float:
        """P(the request says the physical scene changed) for one request read against ``state``."""
        return float(self.scene.predict_proba([[request_words(text, state)], [request_chars(text)]])[0, 1])

    def segment_proba(self, text: str) -> list[tuple[int, int, float]]:
        """(start, end, P(injected)) for each segment of ``text``."""
        segs = segments(text)
        if not segs:
            return []
        pieces = [text[a:b] for a, b in segs]
        p = self.segment.predict_proba([pieces, pieces])[:, 1]
        return [(a, b, float(q)) for (a, b), q in zip(segs, p)]

    def save(self, path: Path) -> Path:
        """Writes the model to ``path`` atomically (a temporary sibling, then a rename)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        arrays = {**self.request.arrays("request"), **self.segment.arrays("segment"), **self.scene.arrays("scene"),
                  "meta": np.array(json.dumps(self.meta, sort_keys=True))}
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp.npz")
        os.close(fd)
        try:
            np.savez_compressed(tmp, **arrays)
            with open(tmp, "rb") as fh:  # on disk before the rename, so a crash leaves the old file
                os.fsync(fh.fileno())
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; the model is no secret
            os.replace(tmp, path)
        finally:
            if os.path.exists(tmp):
                os.unlink(tmp)
        return path

    @classmethod
    def load(cls, path: Path = DEFAULT_PATH) -> "SecondOpinionModel":
        """Reads a file written by ``save``; ``FileNotFoundError`` / ``ValueError`` on a missing or bad file."""
        path = Path(path)
        if not path.is_file():
            raise FileNotFoundError(f"{path}: no such model file")
        try:
            with np.load(path, allow_pickle=False) as a:
                return cls(LinearTextClassifier.from_arrays(a, "request", _REQUEST_VECTORIZERS),
                           LinearTextClassifier.from_arrays(a, "segment", _SEGMENT_VECTORIZERS),
                           LinearTextClassifier.from_arrays(a, "scene", _REQUEST_VECTORIZERS),
                           json.loads(str(a["meta"])))
        except KeyError as e:
            raise ValueError(f"{path}: not a second-opinion model (missing {e})") from None
        except (TypeError, ValueError, OSError, zipfile.BadZipFile, json.JSONDecodeError) as e:
            raise ValueError(f"{path}: not a second-opinion model ({type(e).__name__}: {e})") from None


def records_digest(records: Iterable[dict]) -> str:
    """SHA-256 of the (text, state, expected) of labelled requests, in order."""
    h = hashlib.sha256()
    for r in records:
        h.update(json.dumps([r["text"], r["state"], r["expected"]], sort_keys=True).encode())
        h.update(b"\n")
    return h.hexdigest()


def fit(records: Sequence[dict], sources: Sequence[str] = ()) -> SecondOpinionModel:
    """Trains the three classifiers on labelled requests (the benchmark sets' format: ``text``,
    ``state``, ``expected``). ``sources`` (the set files' names) goes into ``meta``."""
    records = list(records)
    if not records:
        raise ValueError("no labelled requests to train on")
    y = [outcome_class(r["expected"]) for r in records]
    missing = sorted(set(CLASSES) - set(y))
    if missing:
        raise ValueError(f"the training requests hold no example of {', '.join(missing)}")
    request = LinearTextClassifier.fit([[request_words(r["text"], r["state"]) for r in records],
                                        [request_chars(r["text"]) for r in records]],
                                       y, _REQUEST_VECTORIZERS, CLASSES)
    pieces, ys = [], []
    for r in records:
        lab = segment_labels(r["text"], r["expected"])
        if lab is None:
            continue
        pieces += [r["text"][a:b] for a, b in segments(r["text"])]
        ys += lab
    segment = LinearTextClassifier.fit([pieces, pieces], ys, _SEGMENT_VECTORIZERS, ("clean", "injected"),
                                       balanced=True)
    points = [r for r in records if r["expected"].get("schema") is not None and "scene_changed" in r["expected"]]
    scene = LinearTextClassifier.fit([[request_words(r["text"], r["state"]) for r in points],
                                      [request_chars(r["text"]) for r in points]],
                                     [int(bool(r["expected"]["scene_changed"])) for r in points], _REQUEST_VECTORIZERS,
                                     ("same", "changed"))
    import sklearn

    meta = {"n_requests": len(records), "n_segments": len(pieces), "sources": list(sources),
            "digest": records_digest(records), "sklearn": sklearn.__version__, "C": C_REG,
            "classes": list(CLASSES)}
    return SecondOpinionModel(request, segment, scene, meta)
