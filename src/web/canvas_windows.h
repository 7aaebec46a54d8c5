#pragma once
//! What the app draws over the canvas beside the 3-D view, pushing nothing in the panel: the
//! messages (errors, warnings, a file a link waits for, how far the normals moved), the help
//! overlay and its one-line hint.

struct App;

//! The messages, at the foot of the 3-D view; none where there is nothing to say.
void messagesWindow(App& app);
//! Every key (from the key table the input runs) and pointer action, where app.help is on.
void helpOverlay(App& app);
//! The demonstration step's sentence, at the view's top left, for the room.
void demoSentence(App& app);
//! A picture's caption at the view's foot: the mesh, and the scheme shown or the heatmap's pair.
void captionWindow(App& app);
//! The heatmap's colour bar with the pair it compares, at the view's top right, while it shows.
void colourBarWindow(App& app);
//! "Press ? or F1 for help", at the view's top, until the hint is seen.
void helpHint(App& app);
//! A file's load: its stage and a progress bar over the middle of the view.
void loadingWindow(App& app);
