"""Closed-loop operations: navigation, density estimation and the replanning loop on the truth
(`loop`), its scores (`metrics`), a closed loop as a run folder (`runfolder`) and closed-loop
Monte-Carlo ensembles (`ensemble`)."""
