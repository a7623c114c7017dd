"""schemelab.vectors: the column-by-column forms agree with numpy's row-wise ones."""

import numpy as np
import pytest

from schemelab import vectors


@pytest.mark.parametrize("d", [1, 2, 3])
def test_column_forms_equal_numpys_row_forms(d):
    rng = np.random.default_rng(d)
    x = rng.normal(size=(257, d))
    by = np.where(rng.random(257) < 0.3, 0.0, rng.random(257) + 0.1)
    rows = np.flatnonzero(by > 0)
    np.testing.assert_allclose(vectors.norms(x), np.linalg.norm(x, axis=1), rtol=1e-15)
    np.testing.assert_allclose(vectors.squared_norms(x), np.sum(x**2, axis=1), rtol=1e-15)
    np.testing.assert_allclose(vectors.sums(x), x.sum(axis=0), rtol=1e-13)
    np.testing.assert_array_equal(vectors.rows(x, rows), x[rows])
    np.testing.assert_array_equal(vectors.midrange(x), 0.5 * (x.max(axis=0) + x.min(axis=0)))
    expected = np.zeros_like(x)
    expected[rows] = x[rows] / by[rows, None]
    np.testing.assert_array_equal(vectors.divided(x, by, rows), expected)
