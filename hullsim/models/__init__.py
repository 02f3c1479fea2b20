"""The three fidelity levels: coupled (25)-(28), reduced (30a)/(31a), canonical (36)/(45)/(46)."""
