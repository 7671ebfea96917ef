"""Our value for every claim of claims/ball.yaml, from the saved impact times."""
from __future__ import annotations


def claims_values(result: dict) -> dict:
    t = result["times"]
    return {"ball.first_impact": {"value": t[0], "how": "simulated (Python reference)"},
            "ball.interval_ratio": {"value": (t[2] - t[1]) / (t[1] - t[0]),
                                    "how": "ratio of the 2nd to the 1st flight between impacts, simulated"}}
