/* The search page's result summaries read as text, not TeX (book/_ext/search_text.py).
 *
 * Sphinx's searchtools.js builds each summary from the result page's HTML source, where the
 * math is still the TeX that MathJax typesets on that page ("\(\lambda_i\)"). This wraps its
 * Search.htmlToText so that each math element reads as plain text first: Greek letters and a few
 * operators as Unicode, fractions as a/b, accents combined, other commands, braces and the \( \) delimiters dropped. Loaded on every
 * page; it does nothing where searchtools.js is not loaded.
 */
(() => {
  const SYMBOLS = {
    alpha: "α", beta: "β", gamma: "γ", delta: "δ", epsilon: "ε", varepsilon: "ε", zeta: "ζ",
    eta: "η", theta: "θ", kappa: "κ", lambda: "λ", mu: "μ", nu: "ν", xi: "ξ", pi: "π",
    rho: "ρ", sigma: "σ", tau: "τ", phi: "φ", varphi: "φ", chi: "χ", psi: "ψ", omega: "ω",
    Gamma: "Γ", Delta: "Δ", Theta: "Θ", Lambda: "Λ", Xi: "Ξ", Pi: "Π", Sigma: "Σ", Phi: "Φ",
    Psi: "Ψ", Omega: "Ω", approx: "≈", sim: "∼", le: "≤", leq: "≤", ge: "≥", geq: "≥",
    ne: "≠", neq: "≠", pm: "±", times: "×", cdot: "·", infty: "∞", to: "→", propto: "∝",
    ll: "≪", gg: "≫", partial: "∂", sum: "Σ", int: "∫", sqrt: "√", lvert: "|", rvert: "|",
    lesssim: "≲", gtrsim: "≳", equiv: "≡", in: "∈", langle: "⟨", rangle: "⟩", dots: "…",
    ldots: "…", cdots: "⋯", quad: " ", qquad: " ", ell: "ℓ",
  };
  for (const name of ["sin", "cos", "tan", "sinh", "cosh", "tanh", "exp", "ln", "log", "max",
                      "min", "arg", "det", "asin"]) {
    SYMBOLS[name] = ` ${name} `;
  }

  const ACCENTS = { dot: "\u0307", ddot: "\u0308", hat: "\u0302", tilde: "\u0303" };

  const fractions = (tex) => tex
    .replace(/\\[dt]?frac\s*\{([^{}]*)\}\s*\{([^{}]*)\}/g, (_, a, b) => `${a}/${b}`)
    .replace(/\\[dt]?frac\s*(\d)(\d)/g, (_, a, b) => `${a}/${b}`);

  const plain = (tex) => fractions(fractions(tex))
    .replace(/^\s*(\\\(|\\\[|\$\$?)|(\\\)|\\\]|\$\$?)\s*$/g, "")
    .replace(/\\(ddot|dot|hat|tilde)\s*\{?([A-Za-z])\}?/g, (_, a, x) => ` ${x}${ACCENTS[a]}`)
    .replace(/\\([A-Za-z]+)/g, (_, name) => SYMBOLS[name] ?? "")
    .replace(/\\[,;:! ]/g, " ")
    .replace(/[{}]/g, "")
    .replace(/\s+/g, " ")
    .trim();

  document.addEventListener("DOMContentLoaded", () => {
    if (typeof Search === "undefined" || typeof Search.htmlToText !== "function") return;
    const htmlToText = Search.htmlToText;
    Search.htmlToText = (htmlString, anchor) => {
      const doc = new DOMParser().parseFromString(htmlString, "text/html");
      doc.querySelectorAll(".math").forEach((el) => { el.textContent = plain(el.textContent); });
      return htmlToText(doc.documentElement.outerHTML, anchor);
    };
  });
})();
