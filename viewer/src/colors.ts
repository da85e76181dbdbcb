// Colours shared by the scene, the plots and the panel.

// support, lifting, swinging, placing: support feet green, returning feet warm colours
export const PHASE_COLORS = ["#2e9d4a", "#f0a020", "#e0542c", "#b050c8"];
// FL, FR, HL, HR
export const LEG_COLORS = ["#3a7bd5", "#d53a9d", "#2bb5b0", "#8a6d3b"];

export const legColor = (i: number): string => LEG_COLORS[i] ?? "#777";
export const phaseColor = (p: number): string => PHASE_COLORS[p] ?? "#777";
