"""What every reported number means. Results files and logs quote these strings."""

DEFINITIONS: dict[str, str] = {
    "ied": (
        "Instruction Edit Distance score, higher is better: 100 * (1 - Lev(y_hat, y_star) / "
        "max(|y_hat|, |y_star|)) over action tokens such as PLACE(mug_1,in,sink_1) (Tell Me Dave's "
        "normalisation); 100 = exact sequence (two empty sequences: 100)."
    ),
    "ied_raw": "Raw Levenshtein distance between predicted and gold action-token sequences (lower "
    "is better).",
    "end_m": (
        "END, metres, lower is better: Euclidean distance from the trajectory's final robot "
        "position to the instruction's final gold goal - the base position (x, y) if the final "
        "gold action is NAVIGATE, else the gripper position (x, y, z); over instructions whose "
        "gold is not empty."
    ),
    "end_success": (
        "Fraction of instructions whose END is within tolerance: 0.35 m for a base goal, 0.15 m "
        "for a gripper goal."
    ),
    "ndcg@1": (
        "nDCG@1 of the planner's ranking of every candidate it generated for each action segment "
        "of the gold sequence, against the user's hidden utility (W_TASK * goal error + theta* . "
        "psi); relevance = hidden utility min-max scaled to [0, 1] within the segment's "
        "candidates, gain 2^rel - 1; averaged over segments with >= 2 candidates."
    ),
    "ndcg@3": "As ndcg@1 with the top 3 positions.",
    "attribution_accuracy": (
        "Fraction of a run's decomposed corrections for which credit assignment F blamed exactly "
        "the module(s) at fault. At fault (known to the harness only): grounding when the shown "
        "action sequence is not the gold one; planning when a rightly grounded action's segment is "
        "worth less than y*'s to the user's hidden utility by more than 0.05. Blamed: each "
        "module whose final update weight is at least a third of the total (none when no weight)."
    ),
    "attribution_accuracy_ambiguous": (
        "attribution_accuracy over the corrections made on training instructions tagged "
        "ambiguous only: the object acted on has another of its category within 0.6 m, so a "
        "correction toward it may be a wrong referent (grounding) or another standing or placing "
        "spot (planning). Empty when a run made no such correction."
    ),
    "regret": (
        "REG_T: mean over interactions of U*(x, y*) - U*(x, y), the hidden utility of the expert's "
        "trajectory minus that of the trajectory shown (>= 0 when the expert is optimal)."
    ),
}
