r"""Perturbation-direction classifier (paper Sect. 2.5, Eq. 7-8; Algorithm 1, lines 15-16).

Each event ``h^j`` (by default: back, front, up, down and joint grasp) has a Gaussian
likelihood ``p(X | h^j) = N(X; mu^j, Sigma^j)`` over the Kalman state ``X`` (12-dimensional
for the paper's angle features, 18 for letgo's default per-finger forces),
fitted from labelled feature arrays (:class:`GaussianDirectionClassifier`, scikit-learn style
``fit`` / ``predict_proba``). The posterior is updated recursively (Eq. 7-8), in log space:

.. math::
    \log p(h^j | X_k) = \log p(X_k | h^j) + \alpha \log p(h^j | X_{k-1})
                        - \log \sum_i p(X_k | h^i)\, p(h^i | X_{k-1})^\alpha

(:class:`RecursiveBayes`). With ``alpha = 1`` and no floor this is exactly Eq. 7-8.

Why a floor and a forgetting factor: 12-dimensional Gaussians give log-likelihood ratios of
tens per frame, so after a few frames of Eq. 7-8 a wrong class holds a posterior of
``1 - 1e-30`` and the evidence of a new perturbation would need as many frames to overturn it
as were spent building it. Each update therefore (a) tempers the prior by ``alpha < 1``
(exponential forgetting: old evidence decays geometrically) and (b) floors every class at
``p_min`` and renormalises, so any class is at most ``log(1/p_min)`` nats from the top and a
new perturbation can take over within a few frames. The release rule (``t_th``) provides the
consistency in time that the saturated posterior would otherwise have given.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from letgo.core.features import FEATURE_NAMES, FEATURE_SETS

DEFAULT_CLASSES: tuple[str, ...] = ("back", "front", "up", "down", "joint_grasp")
"""The paper's five events (Sect. 2.5), named from the receiver's viewpoint."""

MODEL_FORMAT = "letgo.direction-model"
MODEL_VERSION = 1


class ModelFileError(ValueError):
    """A model file that is corrupt, of another format or version, or does not fit."""


class GaussianDirectionClassifier:
    """One Gaussian per class over the feature vector.

    Args:
        classes: class names; ``fit`` learns exactly these.
        regularization: ridge added to each covariance, as a fraction of its mean variance
            (``Sigma + r * tr(Sigma)/d * I``), plus ``min_variance`` absolute: keeps
            covariances invertible when a class has few samples or a constant feature.
        min_variance: absolute variance floor per feature.
        pooling: beyond the paper, ``lambda`` in [0, 1]: each class's covariance becomes
            ``(1 - lambda) Sigma^j + lambda Sigma_pooled``, with ``Sigma_pooled`` the
            sample-weighted mean of the (regularised) class covariances. 0 is the paper's
            one Gaussian per class with its own covariance; 1 gives every class the same
            covariance (linear discriminant analysis). Why: trained on the cube only, a
            feature vector from another object lies outside every class, and with separate
            covariances the class with the broadest one (in simulation ``relax``) then wins
            whatever the direction; with a shared covariance the nearest mean wins.
    """

    def __init__(
        self,
        classes: Sequence[str] = DEFAULT_CLASSES,
        regularization: float = 1e-2,
        min_variance: float = 1e-6,
        feature_names: Sequence[str] = FEATURE_NAMES,
        pooling: float = 0.0,
    ) -> None:
        if len(set(classes)) != len(classes) or len(classes) < 2:
            raise ValueError("need at least two distinct class names")
        if not 0.0 <= pooling <= 1.0:
            raise ValueError("pooling must be in [0, 1]")
        self.pooling = float(pooling)
        self.classes: tuple[str, ...] = tuple(classes)
        self.feature_names: tuple[str, ...] = tuple(feature_names)
        self.regularization = float(regularization)
        self.min_variance = float(min_variance)
        self.means_: NDArray[np.float64] | None = None
        self.covariances_: NDArray[np.float64] | None = None
        self.n_samples_: NDArray[np.int64] | None = None
        self.metadata: dict[str, Any] = {}

    # -- fitting -----------------------------------------------------------------------------
    def fit(self, X: ArrayLike, y: Sequence[str]) -> GaussianDirectionClassifier:
        """Fit each class's mean and regularised covariance from ``X (n, d)``, labels ``y``."""
        X = np.asarray(X, dtype=np.float64)
        labels = np.asarray(y)
        d = len(self.feature_names)
        if X.ndim != 2 or X.shape[1] != d:
            raise ValueError(f"X must have shape (n, {d}), got {X.shape}")
        if len(labels) != len(X):
            raise ValueError("X and y differ in length")
        if not np.all(np.isfinite(X)):
            raise ValueError("X contains NaN or inf")
        unknown = set(labels.tolist()) - set(self.classes)
        if unknown:
            raise ValueError(f"labels not among the classes: {sorted(unknown)}")
        means, covs, counts = [], [], []
        for c in self.classes:
            Xc = X[labels == c]
            if len(Xc) < 2:
                raise ValueError(f"class {c!r} has {len(Xc)} samples; need at least 2")
            mu = Xc.mean(axis=0)
            cov = np.cov(Xc, rowvar=False, bias=False)
            cov += np.eye(d) * (self.regularization * np.trace(cov) / d + self.min_variance)
            means.append(mu)
            covs.append(cov)
            counts.append(len(Xc))
        self.means_ = np.array(means)
        self.covariances_ = np.array(covs)
        self.n_samples_ = np.array(counts, dtype=np.int64)
        if self.pooling > 0.0:
            weights = self.n_samples_ / self.n_samples_.sum()
            pooled = np.einsum("c,cij->ij", weights, self.covariances_)
            self.covariances_ = (1.0 - self.pooling) * self.covariances_ + self.pooling * pooled
        self._prepare()
        return self

    def _prepare(self) -> None:
        assert self.covariances_ is not None
        try:
            L = np.linalg.cholesky(self.covariances_)
        except np.linalg.LinAlgError as exc:
            raise ValueError("a class covariance is not positive definite") from exc
        # log N(x) = -0.5 |L^{-1}(x - mu)|^2 - sum log diag L - d/2 log 2 pi
        self._L_inv = np.linalg.inv(L)
        d = self.covariances_.shape[1]
        self._log_norm = -np.log(np.diagonal(L, axis1=1, axis2=2)).sum(axis=1) - 0.5 * d * math.log(
            2 * math.pi
        )

    @property
    def is_fitted(self) -> bool:
        return self.means_ is not None

    # -- inference ---------------------------------------------------------------------------
    def log_likelihood(self, X: ArrayLike) -> NDArray[np.float64]:
        """``log p(X | h^j)`` for ``X (..., d)``, returns ``(..., n_classes)``."""
        if self.means_ is None:
            raise RuntimeError("classifier is not fitted")
        X = np.asarray(X, dtype=np.float64)
        if X.ndim == 1:  # the streaming case: one feature vector, fewest numpy calls
            z1 = np.matvec(self._L_inv, X - self.means_)
            return self._log_norm - 0.5 * np.vecdot(z1, z1)
        diff = X[..., None, :] - self.means_  # (..., c, d)
        z = np.einsum("cij,...cj->...ci", self._L_inv, diff)
        return self._log_norm - 0.5 * np.einsum("...ci,...ci->...c", z, z)

    def predict_proba(self, X: ArrayLike) -> NDArray[np.float64]:
        """Single-estimate posterior under uniform priors, ``(n, n_classes)``."""
        ll = self.log_likelihood(X)
        ll = ll - ll.max(axis=-1, keepdims=True)
        p = np.exp(ll)
        return p / p.sum(axis=-1, keepdims=True)

    def predict(self, X: ArrayLike) -> NDArray[np.str_]:
        return np.asarray(self.classes)[np.argmax(self.log_likelihood(X), axis=-1)]

    def score(self, X: ArrayLike, y: Sequence[str]) -> float:
        return float(np.mean(self.predict(X) == np.asarray(y)))

    # -- persistence -------------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        if self.means_ is None or self.covariances_ is None or self.n_samples_ is None:
            raise RuntimeError("classifier is not fitted")
        return {
            "format": MODEL_FORMAT,
            "version": MODEL_VERSION,
            "classes": list(self.classes),
            "feature_names": list(self.feature_names),
            "regularization": self.regularization,
            "min_variance": self.min_variance,
            "pooling": self.pooling,
            "means": self.means_.tolist(),
            "covariances": self.covariances_.tolist(),
            "n_samples": self.n_samples_.tolist(),
            "metadata": self.metadata,
        }

    def save(self, path: str | Path) -> None:
        """Write a versioned JSON model: classes, feature layout, Gaussians, and ``metadata``
        (calibration, thresholds and training provenance recorded by whoever trained it)."""
        Path(path).write_text(json.dumps(self.to_dict(), indent=1))

    @classmethod
    def from_dict(
        cls, data: Mapping[str, Any], expect_feature_names: Sequence[str] | None = None
    ) -> GaussianDirectionClassifier:
        """A model from :meth:`to_dict`'s content. ``expect_feature_names``: the layout it
        must have; default any of :data:`letgo.core.features.FEATURE_SETS`."""

        def need(key: str, kind: type | tuple[type, ...]) -> Any:
            if key not in data:
                raise ModelFileError(f"model file lacks the field {key!r}")
            if not isinstance(data[key], kind):
                raise ModelFileError(f"model field {key!r} has the wrong type")
            return data[key]

        if not isinstance(data, Mapping):
            raise ModelFileError("model file does not hold a JSON object")
        if data.get("format") != MODEL_FORMAT:
            raise ModelFileError(f"not a letgo direction model (format {data.get('format')!r})")
        if data.get("version") != MODEL_VERSION:
            raise ModelFileError(
                f"model version {data.get('version')!r} is not supported (expected {MODEL_VERSION})"
            )
        classes = need("classes", list)
        names = need("feature_names", list)
        known = (
            [tuple(expect_feature_names)]
            if expect_feature_names is not None
            else list(FEATURE_SETS.values())
        )
        if tuple(names) not in known:
            raise ModelFileError(
                f"model feature layout {names} does not match this letgo's "
                f"{[list(k) for k in known]}"
            )
        try:
            means = np.asarray(need("means", list), dtype=np.float64)
            covs = np.asarray(need("covariances", list), dtype=np.float64)
            counts = np.asarray(need("n_samples", list), dtype=np.int64)
        except (TypeError, ValueError) as exc:
            raise ModelFileError(f"model arrays are malformed: {exc}") from exc
        c, d = len(classes), len(names)
        if means.shape != (c, d) or covs.shape != (c, d, d) or counts.shape != (c,):
            raise ModelFileError(
                f"model arrays have shapes {means.shape}, {covs.shape}, {counts.shape}; "
                f"expected ({c}, {d}), ({c}, {d}, {d}), ({c},)"
            )
        if not (np.all(np.isfinite(means)) and np.all(np.isfinite(covs))):
            raise ModelFileError("model arrays contain NaN or inf")
        model = cls(
            classes,
            float(data.get("regularization", 1e-2)),
            float(data.get("min_variance", 1e-6)),
            names,
            float(data.get("pooling", 0.0)),
        )
        model.means_, model.covariances_, model.n_samples_ = means, covs, counts
        model.metadata = dict(data.get("metadata", {}))
        try:
            model._prepare()
        except ValueError as exc:
            raise ModelFileError(str(exc)) from exc
        return model

    @classmethod
    def load(cls, path: str | Path) -> GaussianDirectionClassifier:
        """Read a model written by :meth:`save`; refuse a corrupt or mismatched file with a
        :class:`ModelFileError` that says what is wrong."""
        try:
            text = Path(path).read_text()
        except OSError as exc:
            raise ModelFileError(f"cannot read model file {path}: {exc}") from exc
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise ModelFileError(f"model file {path} is not valid JSON: {exc}") from exc
        return cls.from_dict(data)


class RecursiveBayes:
    """Eq. 7-8 in log space, with forgetting ``alpha`` and floor ``p_min`` (see module doc).

    Args:
        n_classes: number of events.
        forgetting: ``alpha`` in (0, 1]; 1 is the paper's plain recursion.
        floor: ``p_min`` in [0, 1/n); 0 disables the floor.
    """

    def __init__(self, n_classes: int, forgetting: float = 0.9, floor: float = 1e-3) -> None:
        if not 0.0 < forgetting <= 1.0:
            raise ValueError("forgetting must be in (0, 1]")
        if not 0.0 <= floor < 1.0 / n_classes:
            raise ValueError("floor must be in [0, 1/n_classes)")
        self.n_classes = n_classes
        self.forgetting = forgetting
        self.floor = floor
        self.reset()

    def reset(self) -> None:
        """Uniform priors, ``p(h^j) = 1/n``."""
        self._log_posterior = [-math.log(self.n_classes)] * self.n_classes

    @property
    def log_posterior(self) -> NDArray[np.float64]:
        """``log p(h | X)``, ``(n_classes,)``."""
        return np.array(self._log_posterior)

    @log_posterior.setter
    def log_posterior(self, value: ArrayLike) -> None:
        self._log_posterior = np.asarray(value, dtype=np.float64).tolist()

    @property
    def posterior(self) -> NDArray[np.float64]:
        return np.exp(self._log_posterior)

    def update(self, log_likelihood: NDArray[np.float64]) -> NDArray[np.float64]:
        """One step of Eq. 7 with the normaliser of Eq. 8; returns the posterior.

        On Python floats: for a handful of classes each numpy call would cost more than the
        float operations it does (the state is a list; :attr:`log_posterior` is an array)."""
        alpha = self.forgetting
        lls = np.asarray(log_likelihood, dtype=np.float64).tolist()
        a = [ll + alpha * lp for ll, lp in zip(lls, self._log_posterior, strict=True)]
        top = max(a)  # shifted by the largest: no overflow; the normalisation cancels the shift
        if self.floor == 0.0:  # the plain recursion, exactly in log space
            log_norm = math.log(sum([math.exp(v - top) for v in a]))
            self._log_posterior = [v - top - log_norm for v in a]
            return np.exp(self._log_posterior)
        p = [math.exp(v - top) for v in a]
        inv = 1.0 / sum(p)
        floor = self.floor
        p = [v * inv for v in p]
        # Every class keeps >= p_min, so its log is finite (np.maximum: a NaN would stay NaN).
        p = [floor if v < floor else v for v in p]
        inv = 1.0 / sum(p)
        p = [v * inv for v in p]
        self._log_posterior = list(map(math.log, p))
        return np.array(p)
