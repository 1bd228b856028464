"""Quality checks of the product itself: mutants, the sample class, the scan of released files."""
