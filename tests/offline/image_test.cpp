// Tests arrive with the capture-inputs work (issue 3).
