// Filled in by the capture-inputs work (issue 3).
