"""The book's studies: the analysis behind each page's tables and verdicts, where pytest reaches
it. Each module is one study, named for what it measures; the pages call them in a few lines.

    accuracy      the errors of Figs. 2-5 (asymptotic, Bessel, numerical) and the cross-checks of
                  the integrators and Bessel libraries behind them
"""
