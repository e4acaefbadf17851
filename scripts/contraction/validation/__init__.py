"""Validation cases with analytic references."""
