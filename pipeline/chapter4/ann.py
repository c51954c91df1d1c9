"""Section 4.10's black-box models: an MLP and an LSTM network, trained on the DNF's samples.

Both are Keras 3 models on the JAX backend, on the CPU with one thread (the optional `ann`
extra). The MLP is the thesis's: h hidden layers of d ReLU nodes with an L2 penalty, batch
normalisation and dropout, Adam, early stopping when the accuracy on a 10 % validation set has
not improved for `patience` epochs; its hyper-parameters come from scikit-learn's randomised
search with k-fold cross validation. scikit-learn's own MLPClassifier has neither dropout nor
batch normalisation, hence Keras (its scikit-learn wrapper runs inside the search). The LSTM is
the thesis's fixed topology: two LSTM layers of 50 nodes, a dense layer of 64, dropout, fed a
window x_{t-w} .. x_t to predict the decision at t.

Splits are the DNF's: the same training and test participants (`pipeline.chapter4.run.prepare`);
the validation set for early stopping is a seeded share of the training trials, so no sample
of a test participant is ever seen in training or in stopping.
"""

from __future__ import annotations

import os

# Before Keras is imported: its backend, and one CPU thread for XLA (step loops run with
# one thread; parallelism comes from jobs).
os.environ.setdefault("KERAS_BACKEND", "jax")
os.environ.setdefault(
    "XLA_FLAGS", "--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1"
)

from collections.abc import Mapping  # noqa: E402
from dataclasses import dataclass  # noqa: E402

try:
    import keras  # noqa: E402
except ModuleNotFoundError as err:  # the optional extra
    raise ModuleNotFoundError(
        "Section 4.10's networks need the optional 'ann' extra (Keras and JAX): "
        "pip install --constraint requirements.lock -e '.[ann]' (make env installs it)"
    ) from err
import numpy as np  # noqa: E402
from sklearn.model_selection import GroupKFold, ParameterGrid, RandomizedSearchCV  # noqa: E402

from dnf_core.policies import Scenes  # noqa: E402
from pipeline.chapter4.ann_features import (  # noqa: E402
    predictions_grid,
    sample_features,
    sample_rows,
    windows,
)

N_CLASSES = 8  # no block (0) and blocks 1-7: the labels of dnf_core.policies
keras.config.disable_interactive_logging()  # Keras messages to the job log (stderr), not stdout


@dataclass(frozen=True)
class Budget:
    """Runs per condition and the training budget (config `ann.profiles`)."""

    runs: int
    max_epochs: int
    patience: int
    validation_share: float


def mlp(X, y, layers: int, nodes: int, l2: float, dropout: float) -> keras.Model:
    """The thesis's MLP: `layers` x (Dense `nodes` ReLU with L2, batch normalisation,
    dropout), softmax over y's classes (y one-hot, as the scikit-learn wrapper gives it)."""
    inputs = keras.Input(shape=X.shape[1:])
    hidden = inputs
    for _ in range(layers):
        hidden = keras.layers.Dense(
            nodes, activation="relu", kernel_regularizer=keras.regularizers.L2(l2)
        )(hidden)
        hidden = keras.layers.BatchNormalization()(hidden)
        hidden = keras.layers.Dropout(dropout)(hidden)
    outputs = keras.layers.Dense(y.shape[1], activation="softmax")(hidden)
    return _compiled(inputs, outputs)


def lstm(X, y, units: list[int], dense: int, dropout: float) -> keras.Model:
    """The thesis's recurrent network: stacked LSTM layers, a dense ReLU layer, dropout,
    softmax; X is (N, window + 1, F)."""
    inputs = keras.Input(shape=X.shape[1:])
    hidden = inputs
    for k, n in enumerate(units):
        hidden = keras.layers.LSTM(n, return_sequences=k < len(units) - 1)(hidden)
    hidden = keras.layers.Dense(dense, activation="relu")(hidden)
    hidden = keras.layers.Dropout(dropout)(hidden)
    outputs = keras.layers.Dense(y.shape[1], activation="softmax")(hidden)
    return _compiled(inputs, outputs)


class _QuietModel(keras.Model):
    """A functional model whose predict draws no progress bar: Keras's bar writes to stdout
    even with interactive logging off, and scikit-learn's wrapper cannot pass verbose=0."""

    def predict(self, x, verbose=0, **options):
        return super().predict(x, verbose=verbose, **options)


def _compiled(inputs, outputs) -> keras.Model:
    model = _QuietModel(inputs, outputs)
    model.compile(optimizer="adam", loss="categorical_crossentropy", metrics=["accuracy"])
    return model


def _early_stopping(patience: int) -> keras.callbacks.EarlyStopping:
    return keras.callbacks.EarlyStopping(
        monitor="val_accuracy", patience=patience, restore_best_weights=True
    )


def network_input(network: str, scenes: Scenes, window: int) -> tuple[np.ndarray, ...]:
    """Per valid sample of every trial: (trial, sample) indices and the network's input (a
    feature row for the MLP, a window of them for the LSTM)."""
    features = sample_features(scenes)
    t, s = sample_rows(scenes, np.arange(scenes.n_trials))
    X = windows(features, t, s, window) if network == "lstm" else features[t, s]
    return t, s, X.astype(np.float32)


def validation_trials(train: np.ndarray, share: float, seed: int) -> np.ndarray:
    """A seeded share (at least one) of the training trials, held out for early stopping."""
    n = max(1, int(round(share * len(train))))
    return np.sort(np.random.default_rng(seed).permutation(train)[:n])


def train_and_predict(
    network: str,
    scenes: Scenes,
    train: np.ndarray,
    hyper: Mapping,
    budget: Budget,
    seed: int,
) -> tuple[np.ndarray, int]:
    """One seeded run: fit on the training trials (early stopping on held-out ones), then
    predict every sample. Returns the (T, S) predictions and the epochs trained."""
    keras.utils.set_random_seed(seed)
    window = hyper.get("window", 0)
    t, s, X = network_input(network, scenes, window)
    y = keras.utils.to_categorical(scenes.labels[t, s], N_CLASSES)
    held_out = validation_trials(train, budget.validation_share, seed)
    fit_rows = np.isin(t, np.setdiff1d(train, held_out))
    val_rows = np.isin(t, held_out)
    build = {k: v for k, v in hyper.items() if k not in ("batch", "window")}
    model = (lstm if network == "lstm" else mlp)(X, y, **build)
    history = model.fit(
        X[fit_rows],
        y[fit_rows],
        validation_data=(X[val_rows], y[val_rows]),
        batch_size=hyper["batch"],
        epochs=budget.max_epochs,
        callbacks=[_early_stopping(budget.patience)],
        shuffle=True,
        verbose=0,
    )
    predicted = model.predict(X, batch_size=4096).argmax(axis=1)
    return predictions_grid(scenes, t, s, predicted), len(history.history["loss"])


def search_mlp(
    X: np.ndarray,
    labels: np.ndarray,
    groups: np.ndarray,
    space: Mapping[str, list],
    iterations: int,
    folds: int,
    max_epochs: int,
    patience: int,
    seed: int,
) -> dict:
    """scikit-learn's randomised search over the MLP's hyper-parameter grid, k-fold cross
    validation with whole participants per fold (GroupKFold: samples of one person are
    strongly correlated, so a sample-wise split would leak). Returns the best combination,
    its mean CV accuracy and every tried combination's."""
    keras.utils.set_random_seed(seed)
    combos = list(ParameterGrid(dict(space)))
    fit_options = {
        "epochs": max_epochs,
        "validation_split": 0.1,
        "callbacks": [_early_stopping(patience)],
        "verbose": 0,
    }
    search = RandomizedSearchCV(
        keras.wrappers.SKLearnClassifier(model=mlp),
        {
            "model_kwargs": [
                {k: c[k] for k in ("layers", "nodes", "l2", "dropout")} for c in combos
            ],
            "fit_kwargs": [fit_options | {"batch_size": b} for b in sorted(space["batch"])],
        },
        n_iter=min(iterations, len(combos)),
        cv=GroupKFold(n_splits=folds),
        scoring="accuracy",
        refit=False,
        random_state=seed,
    )
    search.fit(X, labels, groups=groups)
    tried = [
        {**p["model_kwargs"], "batch": p["fit_kwargs"]["batch_size"], "cv_accuracy": 100 * float(m)}
        for p, m in zip(
            search.cv_results_["params"], search.cv_results_["mean_test_score"], strict=True
        )
    ]
    best = tried[int(search.best_index_)]
    return {"best": {k: v for k, v in best.items() if k != "cv_accuracy"}, "tried": tried}
