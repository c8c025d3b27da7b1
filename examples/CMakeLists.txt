# Examples are added in examples/<name>/
