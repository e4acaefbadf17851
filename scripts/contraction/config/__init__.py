"""Case files and their validation."""
