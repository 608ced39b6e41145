"""The key constraint of the embedded decoder (lookup_decoding.KeyConstraint), on hand-made logits."""

import numpy as np

from prompted_explore.guidance.embedded.lookup_decoding import KeyConstraint

PIECES = ["x", "y", "z", "yaw", "direction", "dir", "length", '":', '":0.', "0", ".", ",", '"', "}", " "]


def _row(prefer):
    """Logits over PIECES with the given pieces first, in that order."""
    row = np.zeros(len(PIECES))
    for rank, piece in enumerate(prefer):
        row[PIECES.index(piece)] = 10.0 - rank
    return row


def test_keys_are_known_only_inside_a_key_after_u():
    c = KeyConstraint(top_k=8)
    assert c.keys('{"u":1,"x":0.6,"') == (("x", "y", "z", "yaw"), "")
    assert c.keys('{"u":0,"x":0.6,"y":0.1,"dir') == (("x", "y", "direction", "length"), "dir")
    assert c.keys('{"u":1,"x":0.6') is None  # inside a number: the model's own choice
    assert c.keys('{"') is None  # u not written yet


def test_a_push_key_after_u_1_is_replaced_by_the_best_grasp_key():
    c = KeyConstraint(top_k=8)
    text_of = PIECES.__getitem__
    prefix = '{"u":1,"x":0.6,"y":0.1,"'
    assert PIECES[c.pick(_row(["direction", "z", "yaw"]), prefix, text_of)] == "z"
    assert PIECES[c.pick(_row(["z", "direction"]), prefix, text_of)] == "z"  # greedy kept where it fits
    push = '{"u":0,"x":0.6,"y":0.1,"'
    assert PIECES[c.pick(_row(["z", "dir", "length"]), push, text_of)] == "dir"
    assert not c.allows(("x", "y", "direction", "length"), "dir", '":')
    assert c.allows(("x", "y", "direction", "length"), "direction", '":')
    assert PIECES[c.pick(_row(["0", "."]), '{"u":1,"x":', text_of)] == "0"  # numbers are never touched
