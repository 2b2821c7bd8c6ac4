"""The 120 actions of NTU RGB-D 120 and the five the thesis studies.

Names as the data set's papers list them: actions A001-A060 from Shahroudy et al.,
"NTU RGB+D: A Large Scale Dataset for 3D Human Activity Analysis" (CVPR 2016), and
A061-A120 from Liu et al., "NTU RGB+D 120: A Large-Scale Benchmark for 3D Human
Activity Understanding" (TPAMI 2020). Actions A050-A060 and A106-A120 are mutual
(two-person) actions; the pipeline keeps one main body per sample for every action.
"""

from __future__ import annotations

import re

#: Official names of the NTU RGB-D 120 actions, by id ``A001``..``A120``.
ACTION_NAMES: dict[str, str] = {
    f"A{number:03d}": name
    for number, name in enumerate(
        (
            "drink water", "eat meal/snack", "brushing teeth", "brushing hair", "drop",
            "pickup", "throw", "sitting down", "standing up (from sitting position)",
            "clapping", "reading", "writing", "tear up paper", "wear jacket",
            "take off jacket", "wear a shoe", "take off a shoe", "wear on glasses",
            "take off glasses", "put on a hat/cap", "take off a hat/cap", "cheer up",
            "hand waving", "kicking something", "reach into pocket",
            "hopping (one foot jumping)", "jump up", "make a phone call/answer phone",
            "playing with phone/tablet", "typing on a keyboard",
            "pointing to something with finger", "taking a selfie", "check time (from watch)",
            "rub two hands together", "nod head/bow", "shake head", "wipe face", "salute",
            "put the palms together", "cross hands in front (say stop)", "sneeze/cough",
            "staggering", "falling", "touch head (headache)",
            "touch chest (stomachache/heart pain)", "touch back (backache)",
            "touch neck (neckache)", "nausea or vomiting condition",
            "use a fan (with hand or paper)/feeling warm", "punching/slapping other person",
            "kicking other person", "pushing other person", "pat on back of other person",
            "point finger at the other person", "hugging other person",
            "giving something to other person", "touch other person's pocket", "handshaking",
            "walking towards each other", "walking apart from each other",
            # NTU RGB-D 120 extension
            "put on headphone", "take off headphone", "shoot at the basket", "bounce ball",
            "tennis bat swing", "juggling table tennis balls", "hush (quite)", "flick hair",
            "thumb up", "thumb down", "make ok sign", "make victory sign", "staple book",
            "counting money", "cutting nails", "cutting paper (using scissors)",
            "snapping fingers", "open bottle", "sniff (smell)", "squat down", "toss a coin",
            "fold paper", "ball up paper", "play magic cube", "apply cream on face",
            "apply cream on hand back", "put on bag", "take off bag",
            "put something into a bag", "take something out of a bag", "open a box",
            "move heavy objects", "shake fist", "throw up cap/hat", "hands up (both hands)",
            "cross arms", "arm circles", "arm swings", "running on the spot",
            "butt kicks (kick backward)", "cross toe touch", "side kick", "yawn",
            "stretch oneself", "blow nose", "hit other person with something",
            "wield knife towards other person", "knock over other person (hit with body)",
            "grab other person's stuff", "shoot at other person with a gun", "step on foot",
            "high-five", "cheers and drink", "carry something with other person",
            "take a photo of other person", "follow other person",
            "whisper in other person's ear", "exchange things with other person",
            "support somebody with hand",
            "finger-guessing game (playing rock-paper-scissors)",
        ),
        start=1,
    )
}  # fmt: skip
#: The actions of the thesis (section 4.1), in its order.
THESIS_ACTIONS: tuple[str, ...] = ("A001", "A007", "A023", "A032", "A038")


def action_name(action: str) -> str:
    """The official name of ``action`` (e.g. ``"A038"`` -> ``"salute"``).

    Raises ValueError for anything that is not one of the 120 action ids.
    """
    try:
        return ACTION_NAMES[action]
    except (KeyError, TypeError):
        raise ValueError(
            f"{action!r} is not an NTU RGB-D 120 action id; expected A001..A120"
        ) from None


def action_label(action: str) -> str:
    """``"A038 salute"``: the id and name, as figures label an action."""
    return f"{action} {action_name(action)}"


def action_slug(action: str) -> str:
    """The action name as a file-name part: ``"A023"`` -> ``"hand_waving"``."""
    name = action_name(action).split(" (")[0]
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")
