// written in main
