package org.robolanes.lanes.parser;

import org.antlr.runtime.CharStream;
import org.eclipse.xtext.nodemodel.impl.NodeModelBuilder;
import org.eclipse.xtext.parser.IParseResult;
import org.robolanes.lanes.parser.antlr.LanesParser;
import org.robolanes.robotclass.parser.InputLimits;

/** The generated parser, refusing text past the {@link InputLimits}. */
public class BoundedLanesParser extends LanesParser {

	@Override
	protected IParseResult doParse(String ruleName, CharStream in, NodeModelBuilder builder, int initialLookAhead) {
		return InputLimits.parseWithin(in, builder, () -> super.doParse(ruleName, in, builder, initialLookAhead));
	}
}
