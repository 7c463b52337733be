"""Eq. 7-8 and the Gaussian likelihoods, and the model file."""

import json
from pathlib import Path

import numpy as np
import pytest

from letgo.core.classifier import (
    DEFAULT_CLASSES,
    GaussianDirectionClassifier,
    ModelFileError,
    RecursiveBayes,
)


def separated_data(
    rng: np.random.Generator, n: int = 200
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    centres = rng.normal(0, 1.0, (5, 12)) * 3.0
    X = np.concatenate([c + rng.normal(0, 0.3, (n, 12)) for c in centres])
    y = np.repeat(np.array(DEFAULT_CLASSES), n)
    return X, y, centres


def test_recovers_labels_of_well_separated_gaussians() -> None:
    rng = np.random.default_rng(0)
    X, y, centres = separated_data(rng)
    model = GaussianDirectionClassifier().fit(X, y)
    Xt, yt, _ = separated_data(np.random.default_rng(0))  # same centres, new draws below
    Xt = np.concatenate([c + np.random.default_rng(5).normal(0, 0.3, (50, 12)) for c in centres])
    yt = np.repeat(np.array(DEFAULT_CLASSES), 50)
    assert model.score(Xt, yt) > 0.99
    np.testing.assert_allclose(model.means_, centres, atol=0.1)
    p = model.predict_proba(Xt)
    np.testing.assert_allclose(p.sum(axis=1), 1.0)


def test_log_likelihood_is_the_gaussian_density() -> None:
    from scipy.stats import multivariate_normal

    rng = np.random.default_rng(1)
    X, y, _ = separated_data(rng, 40)
    model = GaussianDirectionClassifier().fit(X, y)
    x = X[3]
    expected = [
        multivariate_normal(model.means_[c], model.covariances_[c]).logpdf(x) for c in range(5)
    ]
    np.testing.assert_allclose(model.log_likelihood(x), expected, rtol=1e-9)


def test_regularisation_keeps_degenerate_classes_invertible() -> None:
    X = np.zeros((10, 12))
    X[5:] = 1.0  # every feature constant within each class
    model = GaussianDirectionClassifier(classes=("a", "b")).fit(X, ["a"] * 5 + ["b"] * 5)
    assert np.all(np.isfinite(model.log_likelihood(X)))
    with pytest.raises(ValueError, match="not among"):
        GaussianDirectionClassifier(classes=("a", "b")).fit(X, ["a"] * 9 + ["c"])
    with pytest.raises(ValueError, match="at least 2"):
        GaussianDirectionClassifier(classes=("a", "b")).fit(X, ["a"] * 9 + ["b"])


def test_recursive_bayes_is_eq_7_8_without_floor_and_forgetting() -> None:
    bayes = RecursiveBayes(3, forgetting=1.0, floor=0.0)
    lik = np.array([[0.5, 0.3, 0.2], [0.1, 0.6, 0.3]])
    prior = np.full(3, 1 / 3)
    for li in lik:
        post = bayes.update(np.log(li))
        prior = li * prior / (li * prior).sum()  # Eq. 7 with the normaliser of Eq. 8
        np.testing.assert_allclose(post, prior)
    bayes.reset()
    np.testing.assert_allclose(bayes.posterior, 1 / 3)


def test_posterior_can_switch_within_one_perturbation() -> None:
    """After 50 frames of strong evidence for class 0, class 1 takes over within a few frames."""
    ll_a = np.array([0.0, -30.0, -30.0])
    ll_b = np.array([-30.0, 0.0, -30.0])
    plain = RecursiveBayes(3, forgetting=1.0, floor=0.0)
    robust = RecursiveBayes(3, forgetting=0.9, floor=1e-3)
    for _ in range(50):
        plain.update(ll_a)
        robust.update(ll_a)
    switched_plain = switched_robust = None
    for k in range(1, 60):
        if switched_plain is None and np.argmax(plain.update(ll_b)) == 1:
            switched_plain = k
        if switched_robust is None and np.argmax(robust.update(ll_b)) == 1:
            switched_robust = k
    assert switched_robust is not None and switched_robust <= 2
    assert switched_plain is None or switched_plain > 40
    assert robust.posterior.min() >= 1e-3 * 0.99


def test_save_load_roundtrip(tmp_path: Path) -> None:
    rng = np.random.default_rng(2)
    X, y, _ = separated_data(rng, 30)
    model = GaussianDirectionClassifier().fit(X, y)
    model.metadata = {"calibration": {"t_th_s": 0.25}}
    path = tmp_path / "model.json"
    model.save(path)
    loaded = GaussianDirectionClassifier.load(path)
    assert loaded.classes == model.classes and loaded.metadata == model.metadata
    np.testing.assert_allclose(loaded.log_likelihood(X[:5]), model.log_likelihood(X[:5]))


@pytest.mark.parametrize(
    ("mutate", "message"),
    [
        (lambda d: d.update(format="other"), "not a letgo direction model"),
        (lambda d: d.update(version=99), "version 99"),
        (lambda d: d.update(feature_names=d["feature_names"][:-1]), "feature layout"),
        (lambda d: d.update(means=d["means"][:-1]), "shapes"),
        (lambda d: d.pop("covariances"), "lacks the field 'covariances'"),
        (lambda d: d["means"][0].__setitem__(0, None), "malformed|NaN"),
        (lambda d: d["covariances"][0][0].__setitem__(0, -5.0), "positive definite"),
    ],
)
def test_corrupt_or_mismatched_model_is_refused(tmp_path: Path, mutate, message: str) -> None:
    rng = np.random.default_rng(3)
    X, y, _ = separated_data(rng, 30)
    data = GaussianDirectionClassifier().fit(X, y).to_dict()
    mutate(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(ModelFileError, match=message):
        GaussianDirectionClassifier.load(path)


def test_truncated_file_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "trunc.json"
    rng = np.random.default_rng(4)
    X, y, _ = separated_data(rng, 30)
    GaussianDirectionClassifier().fit(X, y).save(path)
    path.write_text(path.read_text()[:200])
    with pytest.raises(ModelFileError, match="not valid JSON"):
        GaussianDirectionClassifier.load(path)
    with pytest.raises(ModelFileError, match="cannot read"):
        GaussianDirectionClassifier.load(tmp_path / "missing.json")
