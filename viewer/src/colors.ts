// Colours shared by the scene, the plots and the panel.

// support, lifting, swinging, placing: support feet green, returning feet warm colours
export const PHASE_COLORS = ["#2e9d4a", "#f0a020", "#e0542c", "#b050c8"];
// one per leg, in the order of robot.legs: Chariot III's FL, FR, HL, HR first, then four more for
// robots of up to eight legs (any two at least 32 apart in CIE L*a*b*, ΔE*76, and readable on white)
export const LEG_COLORS = ["#3a7bd5", "#d53a9d", "#2bb5b0", "#8a6d3b", "#7c8a16", "#b8233e", "#1e2f7a", "#444444"];

// beyond eight legs the hues repeat at the golden angle: still different, no longer far apart
export const legColor = (i: number): string => LEG_COLORS[i] ?? `hsl(${(i * 137.5) % 360}, 60%, 40%)`;
export const phaseColor = (p: number): string => PHASE_COLORS[p] ?? "#777";
